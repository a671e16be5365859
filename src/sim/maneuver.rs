//! Maneuvers of the 6-DOF model and the stern-plane actuator loads they impose (report 3.1).
//!
//! # Stern-plane actuator
//! The planes follow a command `delta_c` through a servo with the angle and rate limits of
//! table 1 (35 degrees, 5 deg/s):
//!
//! ```text
//! r_d    = clamp(k_p (clamp(delta_c, -35 deg, 35 deg) - delta), -5 deg/s, 5 deg/s)
//! delta'' = (r_d - delta') / tau_r          k_p = 2 1/s, tau_r = 0.1 s
//! ```
//!
//! (a rate loop inside a position loop; both poles real, so the angle does not overshoot). The
//! torque the actuator must deliver is the surface's inertia and bearing damping plus the
//! hydrodynamic hinge moment of eq. 32 at the current surge, heave and pitch rate:
//!
//! ```text
//! T_a = Jt delta'' + B delta' + rho A_s C_s l_p (u^2 delta + u w + l_p u q)
//! ```
//!
//! with `Jt = Js + Jm = 23200 kg m^2`, `B = B1 + B2 = 226000 N m s/rad` and the flagship planes
//! (`docs/errata.md`; A_s = 3 m^2, h_s = 2.5 m, l_p = 0.15 m). The actuator's mechanical power is
//! `P = T_a delta'` (four-quadrant: `P < 0` when the water drives the planes back). The energy
//! drawn without regeneration is `E+ = int max(P, 0) dt` (our `energy_j`), the net energy
//! `int P dt`. Both are integrated as states, so they are as accurate as the motion.
//!
//! The hull forces of the planes use table 4's `Z_ds`, `M_ds` (see [`super::model`]); the hinge
//! moment uses eq. 32 with the flagship planes, as the task prescribes. The two are not consistent:
//! table 4's `Z_ds u^2 = -1.58e5 u^2` N/rad is 17 times the lift `rho u^2 A_s C_s` of two 3 m^2
//! planes. This is the main reason our actuator loads are smaller than the report's table 2 (see
//! [`super::requirements`]).
//!
//! # Scenarios
//! - **Full sweep and hold** (figures 7-8; the ONR test of ref. \[1\]): at `u0 = 8 m/s` the planes
//!   are commanded to +35 degrees, held, commanded to -35 degrees, held, and returned to 0, each
//!   move at the 5 deg/s rate limit (7 s for 35 degrees). Defaults: hold 10 s, coast 10 s: 58 s.
//!   The report gives no durations; we chose holds long enough for the loads to settle.
//! - **Emergency surfacing with ballast blow** (figures 9-10): from 150 m at 8 m/s the main
//!   ballast is blown, adding buoyancy `dB(t) = 0.05 W (1 - exp(-t / 15 s))` at the centre of
//!   buoyancy, while the planes track a pitch angle of 15 degrees bow-up,
//!   `delta_c = k_theta e + k_q q + k_i int e dt` with `e = theta - theta_ref` (`k_theta = 2`,
//!   `k_q = 20 s`, `k_i = 0.1 1/s`; the integral only runs while `|e| < 5 deg`, so it does not
//!   wind up during the initial pitch-up, and removes the steady error). The run ends
//!   when the body origin reaches the surface (`z = 0`, found by an event on the dense output)
//!   or after 400 s. The report gives neither the blow nor the pitch law; a 5 % blow is a
//!   partial main-ballast blow at depth, and 15 degrees a moderate surfacing angle.
//!
//! # References
//! - Report section 3.1, table 1, table 2, figures 7-10; appendix A.2, eq. 30-33.
//! - G. D. Watt, DRDC Atlantic TR 2007-008 (rising maneuvers, ballast blow).

use super::integrator::{integrate, locate_event, Control, Stats, Tolerances};
use super::model::{BodyState, Inputs, Submarine, Vector6};
use super::SimError;
use crate::plant::ControlSurface;
use nalgebra::SVector;

/// The full maneuver state: `[eta (6), nu (6), delta, delta', E_net, E+, int e dt]`.
pub type ManeuverState = SVector<f64, 17>;

/// The pitch error below which the surfacing controller integrates, rad.
const INTEGRATION_BAND: f64 = 5.0 * DEG;

/// One degree in radians.
const DEG: f64 = std::f64::consts::PI / 180.0;

/// Where the lift in the hinge moment of eq. 32 comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum HingeLift {
    /// Hoerner's slope for the flagship planes: `rho A_s C_s` per `u^2` (eq. 30-31).
    Hoerner,
    /// The planes' lift implied by table 4's hull derivative: `|Z_ds|` per `u^2` (N s^2/m^2).
    HullDerivative(f64),
}

impl HingeLift {
    /// Table 4's `Z_ds = -1.58e5`.
    pub fn table4() -> Self {
        HingeLift::HullDerivative(1.58e5)
    }
}

/// The stern-plane actuator and its load model.
#[derive(Debug, Clone, PartialEq)]
pub struct SternPlaneActuator {
    /// Planes for the hinge moment (eq. 32); their `speed` is ignored, the current `u` is used.
    pub surface: ControlSurface,
    /// The lift model of the hinge moment.
    pub lift: HingeLift,
    /// Surface plus motor inertia `Jt`, kg m^2.
    pub inertia: f64,
    /// Bearing damping `B`, N m s/rad.
    pub damping: f64,
    /// Angle limit, rad.
    pub max_angle: f64,
    /// Rate limit, rad/s.
    pub max_rate: f64,
    /// Position-loop gain `k_p`, 1/s.
    pub position_gain: f64,
    /// Rate-loop time constant `tau_r`, s.
    pub rate_time_constant: f64,
}

impl SternPlaneActuator {
    /// The flagship actuator with the limits of table 1.
    pub fn flagship() -> Self {
        SternPlaneActuator {
            surface: ControlSurface::flagship(),
            lift: HingeLift::Hoerner,
            inertia: 23200.0,
            damping: 226000.0,
            max_angle: 35.0 * DEG,
            max_rate: 5.0 * DEG,
            position_gain: 2.0,
            rate_time_constant: 0.1,
        }
    }

    /// The plane acceleration the servo produces for a command.
    pub fn acceleration(&self, command: f64, angle: f64, rate: f64) -> f64 {
        let c = command.clamp(-self.max_angle, self.max_angle);
        let desired = (self.position_gain * (c - angle)).clamp(-self.max_rate, self.max_rate);
        (desired - rate) / self.rate_time_constant
    }

    /// The hinge moment of eq. 32 at surge `u`, heave `w`, pitch rate `q` and angle `delta`, N m.
    pub fn hinge_moment(&self, u: f64, w: f64, q: f64, delta: f64) -> f64 {
        match self.lift {
            HingeLift::Hoerner => self.surface.hinge_moment(u, w, q, delta),
            HingeLift::HullDerivative(z) => {
                let l = self.surface.arm;
                z.abs() * l * (u * u * delta + u * w + l * u * q)
            }
        }
    }

    /// The actuator torque `Jt delta'' + B delta' + M_f(u, w, q, delta)`, N m.
    pub fn torque(&self, nu: &Vector6, angle: f64, rate: f64, acceleration: f64) -> f64 {
        self.inertia * acceleration
            + self.damping * rate
            + self.hinge_moment(nu[0], nu[2], nu[4], angle)
    }
}

/// The full sweep and hold of the stern planes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FullSweep {
    /// Cruise speed, m/s.
    pub speed: f64,
    /// Starting depth, m.
    pub depth: f64,
    /// Hold time at each extreme, s.
    pub hold: f64,
    /// Time after the return to zero, s.
    pub coast: f64,
}

impl Default for FullSweep {
    fn default() -> Self {
        FullSweep {
            speed: 8.0,
            depth: 150.0,
            hold: 10.0,
            coast: 10.0,
        }
    }
}

/// The emergency surfacing with ballast blow.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EmergencySurfacing {
    /// Cruise speed, m/s.
    pub speed: f64,
    /// Starting depth, m.
    pub depth: f64,
    /// Blown buoyancy as a fraction of the weight.
    pub blow_fraction: f64,
    /// Time constant of the blow, s.
    pub blow_time_constant: f64,
    /// Pitch reference, rad (bow-up positive).
    pub pitch_reference: f64,
    /// Pitch gain `k_theta`, rad/rad.
    pub pitch_gain: f64,
    /// Pitch-rate gain `k_q`, s.
    pub rate_gain: f64,
    /// Integral gain `k_i`, 1/s.
    pub integral_gain: f64,
    /// Longest run, s.
    pub max_time: f64,
}

impl Default for EmergencySurfacing {
    fn default() -> Self {
        EmergencySurfacing {
            speed: 8.0,
            depth: 150.0,
            blow_fraction: 0.05,
            blow_time_constant: 15.0,
            pitch_reference: 15.0 * DEG,
            pitch_gain: 2.0,
            rate_gain: 20.0,
            integral_gain: 0.1,
            max_time: 400.0,
        }
    }
}

/// A maneuver to simulate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Scenario {
    /// Full sweep and hold (figures 7-8).
    FullSweep(FullSweep),
    /// Emergency surfacing (figures 9-10).
    EmergencySurfacing(EmergencySurfacing),
}

impl Scenario {
    /// The scenario of a CLI or `.bg` name with default parameters (`full-sweep` or
    /// `full_sweep`, `emergency-surfacing` or `emergency_surfacing`).
    pub fn from_name(name: &str) -> Option<Self> {
        match name.replace('_', "-").as_str() {
            "full-sweep" => Some(Scenario::FullSweep(FullSweep::default())),
            "emergency-surfacing" => {
                Some(Scenario::EmergencySurfacing(EmergencySurfacing::default()))
            }
            _ => None,
        }
    }

    /// The scenario's CLI name.
    pub fn name(&self) -> &'static str {
        match self {
            Scenario::FullSweep(_) => "full-sweep",
            Scenario::EmergencySurfacing(_) => "emergency-surfacing",
        }
    }

    /// Cruise speed, m/s.
    pub fn speed(&self) -> f64 {
        match self {
            Scenario::FullSweep(s) => s.speed,
            Scenario::EmergencySurfacing(s) => s.speed,
        }
    }

    /// The run's planned end, s.
    pub fn duration(&self, actuator: &SternPlaneActuator) -> f64 {
        match self {
            Scenario::FullSweep(s) => {
                let sweep = actuator.max_angle / actuator.max_rate;
                4.0 * sweep + 2.0 * s.hold + s.coast
            }
            Scenario::EmergencySurfacing(s) => s.max_time,
        }
    }

    /// The plane command at time `t` in state `x`, rad.
    fn command(&self, actuator: &SternPlaneActuator, t: f64, x: &ManeuverState) -> f64 {
        match self {
            Scenario::FullSweep(s) => {
                let sweep = actuator.max_angle / actuator.max_rate;
                let t1 = sweep + s.hold;
                let t2 = t1 + 2.0 * sweep + s.hold;
                if t < t1 {
                    actuator.max_angle
                } else if t < t2 {
                    -actuator.max_angle
                } else {
                    0.0
                }
            }
            Scenario::EmergencySurfacing(s) => {
                s.pitch_gain * (x[4] - s.pitch_reference)
                    + s.rate_gain * x[10]
                    + s.integral_gain * x[16]
            }
        }
    }

    /// The blown buoyancy at time `t`, N.
    fn ballast(&self, sub: &Submarine, t: f64) -> f64 {
        match self {
            Scenario::FullSweep(_) => 0.0,
            Scenario::EmergencySurfacing(s) => {
                s.blow_fraction * sub.hull.weight() * (1.0 - (-t / s.blow_time_constant).exp())
            }
        }
    }

    /// The starting depth, m.
    fn depth(&self) -> f64 {
        match self {
            Scenario::FullSweep(s) => s.depth,
            Scenario::EmergencySurfacing(s) => s.depth,
        }
    }
}

/// Everything derived at one instant.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Sample {
    /// Time, s.
    pub t: f64,
    /// Depth `z`, m.
    pub depth: f64,
    /// Pitch angle `theta`, rad.
    pub pitch: f64,
    /// Surge `u`, m/s.
    pub surge: f64,
    /// Heave `w`, m/s.
    pub heave: f64,
    /// Pitch rate `q`, rad/s.
    pub pitch_rate: f64,
    /// Plane command, rad.
    pub command: f64,
    /// Plane angle, rad.
    pub stern: f64,
    /// Plane rate, rad/s.
    pub stern_rate: f64,
    /// Actuator torque, N m.
    pub torque: f64,
    /// Actuator power `T_a delta'`, W.
    pub power: f64,
    /// Energy drawn `int max(P, 0) dt`, J.
    pub energy: f64,
    /// Net energy `int P dt`, J.
    pub net_energy: f64,
    /// Blown buoyancy, N.
    pub ballast: f64,
}

/// The outcome of a maneuver.
#[derive(Debug, Clone, PartialEq)]
pub struct ManeuverResult {
    /// The scenario's name.
    pub name: &'static str,
    /// Samples at the configured interval (and at the end).
    pub samples: Vec<Sample>,
    /// Largest `|P|`, W (four-quadrant peak).
    pub peak_power_w: f64,
    /// Largest motoring power `max P`, W.
    pub peak_motoring_w: f64,
    /// Largest regenerating power `max(-P)`, W.
    pub peak_regenerating_w: f64,
    /// Largest `|T_a|`, N m.
    pub peak_torque_nm: f64,
    /// Energy drawn without regeneration `int max(P, 0) dt`, J.
    pub energy_j: f64,
    /// Net energy `int P dt`, J.
    pub net_energy_j: f64,
    /// End of the run, s.
    pub duration_s: f64,
    /// Time the surface was reached (emergency surfacing), s.
    pub surfaced_at_s: Option<f64>,
    /// Integrator counters.
    pub stats: Stats,
}

/// How to run a maneuver.
#[derive(Debug, Clone, PartialEq)]
pub struct ManeuverConfig {
    /// The submarine (its cruise speed is replaced by the scenario's).
    pub submarine: Submarine,
    /// The stern-plane actuator.
    pub actuator: SternPlaneActuator,
    /// Integrator tolerances.
    pub tolerances: Tolerances,
    /// Interval between stored samples, s.
    pub sample_interval: f64,
}

impl Default for ManeuverConfig {
    fn default() -> Self {
        ManeuverConfig {
            submarine: Submarine::virginia(8.0),
            actuator: SternPlaneActuator::flagship(),
            tolerances: Tolerances {
                h_max: 0.25,
                ..Tolerances::default()
            },
            sample_interval: 0.1,
        }
    }
}

/// The right-hand side and the derived quantities at `(t, x)`.
struct System<'a> {
    scenario: &'a Scenario,
    sub: &'a Submarine,
    act: &'a SternPlaneActuator,
}

impl System<'_> {
    /// Returns the derivative and the sample.
    fn eval(&self, t: f64, x: &ManeuverState) -> (ManeuverState, Sample) {
        let body: BodyState = x.fixed_rows::<12>(0).into_owned();
        let (angle, rate) = (x[12], x[13]);
        let command = self.scenario.command(self.act, t, x);
        let accel = self.act.acceleration(command, angle, rate);
        let ballast = self.scenario.ballast(self.sub, t);
        let inputs = Inputs {
            rudder: 0.0,
            stern: angle,
            ballast,
        };
        let db = self.sub.derivative(&body, &inputs);
        let nu: Vector6 = body.fixed_rows::<6>(6).into_owned();
        let torque = self.act.torque(&nu, angle, rate, accel);
        let power = torque * rate;
        let mut dx = ManeuverState::zeros();
        dx.fixed_rows_mut::<12>(0).copy_from(&db);
        dx[12] = rate;
        dx[13] = accel;
        dx[14] = power;
        dx[15] = power.max(0.0);
        if let Scenario::EmergencySurfacing(s) = self.scenario {
            let e = x[4] - s.pitch_reference;
            if e.abs() < INTEGRATION_BAND {
                dx[16] = e;
            }
        }
        let sample = Sample {
            t,
            depth: x[2],
            pitch: x[4],
            surge: x[6],
            heave: x[8],
            pitch_rate: x[10],
            command: command.clamp(-self.act.max_angle, self.act.max_angle),
            stern: angle,
            stern_rate: rate,
            torque,
            power,
            energy: x[15],
            net_energy: x[14],
            ballast,
        };
        (dx, sample)
    }
}

/// Refuses, before any work, a maneuver whose planned length (the holds and coast of a full
/// sweep, the longest run of a surfacing) is not a finite number of seconds, or whose
/// integration steps (`duration / h_max`) or stored samples (`duration / sample_interval`) would
/// exceed [`crate::limits::MAX_SIMULATION_STEPS`].
pub fn check_size(scenario: &Scenario, config: &ManeuverConfig) -> Result<(), SimError> {
    let t_end = scenario.duration(&config.actuator);
    if !(t_end.is_finite() && t_end > 0.0) {
        return Err(SimError::InvalidDesign {
            reason: format!(
                "the planned length of `{}` must be a finite number > 0 s, got {t_end}",
                scenario.name()
            ),
        });
    }
    let limit = crate::limits::MAX_SIMULATION_STEPS as f64;
    let h_max = config.tolerances.h_max.clamp(1e-6, 1e6);
    let dt = config.sample_interval.max(1e-3);
    let steps = t_end / h_max;
    let samples = t_end / dt;
    if steps > limit || samples > limit {
        let longest = (limit * h_max).min(limit * dt);
        return Err(SimError::InvalidDesign {
            reason: format!(
                "a `{}` run of {t_end} s is above the limit of {} integration steps of {h_max} s \
                 or samples of {dt} s (at most {longest:.0} s here; \
                 `cauer::limits::MAX_SIMULATION_STEPS`)",
                scenario.name(),
                crate::limits::MAX_SIMULATION_STEPS
            ),
        });
    }
    Ok(())
}

/// Runs a maneuver. `progress` is called with the fraction of the planned duration done. The
/// size is checked first ([`check_size`]).
pub fn run(
    scenario: &Scenario,
    config: &ManeuverConfig,
    progress: &mut dyn FnMut(f64),
) -> Result<ManeuverResult, SimError> {
    check_size(scenario, config)?;
    let mut sub = config.submarine.clone();
    sub.cruise_speed = scenario.speed();
    let system = System {
        scenario,
        sub: &sub,
        act: &config.actuator,
    };
    let mut x0 = ManeuverState::zeros();
    x0[2] = scenario.depth();
    x0[6] = scenario.speed();
    let t_end = scenario.duration(&config.actuator);
    let dt = config.sample_interval.max(1e-3);
    let mut samples = vec![system.eval(0.0, &x0).1];
    let mut next = dt;
    let mut surfaced = None;
    // Running extremes over the step ends as well as the samples: (max P, max -P, max |T|).
    let mut extremes = (0.0f64, 0.0f64, 0.0f64);
    let surfacing = matches!(scenario, Scenario::EmergencySurfacing(_));
    let (t_final, x_final, stats) = integrate(
        |t, x: &ManeuverState| system.eval(t, x).0,
        0.0,
        x0,
        t_end,
        &config.tolerances,
        |step| {
            let mut t_stop = step.t1;
            let mut control = Control::Continue;
            if surfacing {
                if let Some(t) = locate_event(step, |_, y| y[2]) {
                    t_stop = t;
                    surfaced = Some(t);
                    control = Control::Stop;
                }
            }
            while next <= t_stop {
                samples.push(system.eval(next, &step.interpolate(next)).1);
                next += dt;
            }
            if control == Control::Stop && samples.last().map(|s| s.t) != Some(t_stop) {
                samples.push(system.eval(t_stop, &step.interpolate(t_stop)).1);
            }
            if control == Control::Continue {
                let s = system.eval(step.t1, &step.y1).1;
                extremes = (
                    extremes.0.max(s.power),
                    extremes.1.max(-s.power),
                    extremes.2.max(s.torque.abs()),
                );
            }
            progress((step.t1 / t_end).min(1.0));
            control
        },
    )?;
    if surfaced.is_none() && samples.last().map(|s| s.t) != Some(t_final) {
        samples.push(system.eval(t_final, &x_final).1);
    }
    let last = samples.last().copied().unwrap_or(samples[0]);
    let fold = |f: &dyn Fn(&Sample) -> f64, init: f64| samples.iter().map(f).fold(init, f64::max);
    let motoring = fold(&|s| s.power, extremes.0);
    let regenerating = fold(&|s| -s.power, extremes.1);
    Ok(ManeuverResult {
        name: scenario.name(),
        peak_power_w: motoring.max(regenerating),
        peak_motoring_w: motoring,
        peak_regenerating_w: regenerating,
        peak_torque_nm: fold(&|s| s.torque.abs(), extremes.2),
        energy_j: last.energy,
        net_energy_j: last.net_energy,
        duration_s: last.t,
        surfaced_at_s: surfaced,
        stats,
        samples,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_maneuver_longer_than_the_limit_is_refused_before_the_work() {
        let config = ManeuverConfig::default();
        for hold in [1e9, f64::INFINITY, f64::NAN] {
            let s = Scenario::FullSweep(FullSweep {
                hold,
                ..FullSweep::default()
            });
            let err = run(&s, &config, &mut |_| {}).unwrap_err().to_string();
            assert!(
                err.contains("MAX_SIMULATION_STEPS") || err.contains("finite"),
                "{hold}: {err}"
            );
        }
        let s = Scenario::EmergencySurfacing(EmergencySurfacing {
            max_time: 1e12,
            ..EmergencySurfacing::default()
        });
        assert!(check_size(&s, &config).is_err());
        assert!(check_size(&Scenario::FullSweep(FullSweep::default()), &config).is_ok());
    }

    #[test]
    fn servo_respects_rate_and_angle_limits() {
        let config = ManeuverConfig::default();
        let r = run(
            &Scenario::FullSweep(FullSweep::default()),
            &config,
            &mut |_| {},
        )
        .unwrap();
        let act = &config.actuator;
        for s in &r.samples {
            // Within integration error (the servo law is only piecewise smooth).
            assert!(s.stern.abs() <= act.max_angle * (1.0 + 1e-4), "{}", s.stern);
            assert!(
                s.stern_rate.abs() <= act.max_rate * (1.0 + 1e-3),
                "{}",
                s.stern_rate
            );
        }
        // The planes reach both extremes.
        let max = r.samples.iter().map(|s| s.stern).fold(f64::MIN, f64::max);
        let min = r.samples.iter().map(|s| s.stern).fold(f64::MAX, f64::min);
        assert!(max > 34.9 * DEG && min < -34.9 * DEG, "{max} {min}");
        assert!((r.duration_s - 58.0).abs() < 1e-9);
        // The drawn energy bounds the net energy and the integral of the sampled power.
        assert!(r.energy_j >= r.net_energy_j);
        let trapz: f64 = r
            .samples
            .windows(2)
            .map(|w| 0.5 * (w[0].power.max(0.0) + w[1].power.max(0.0)) * (w[1].t - w[0].t))
            .sum();
        assert!(
            (trapz / r.energy_j - 1.0).abs() < 0.02,
            "{trapz} {}",
            r.energy_j
        );
    }

    #[test]
    fn hold_torque_is_the_hinge_moment() {
        // During the hold the servo is at rest, so the torque is eq. 32 at the current motion.
        let config = ManeuverConfig::default();
        let r = run(
            &Scenario::FullSweep(FullSweep::default()),
            &config,
            &mut |_| {},
        )
        .unwrap();
        let s = r
            .samples
            .iter()
            .find(|s| (s.t - 12.0).abs() < 1e-6)
            .unwrap();
        let c = ControlSurface::flagship();
        let m = c.hinge_moment(s.surge, s.heave, s.pitch_rate, s.stern);
        assert!((s.torque - m).abs() < 1e-3 * m.abs(), "{} {m}", s.torque);
        // At the start of the move (t = 0) only the inertia acts: Jt * (5 deg/s) / 0.1 s.
        let t0 = r.samples[0].torque;
        assert!((t0 - 23200.0 * 5.0 * DEG / 0.1).abs() < 1e-6 * t0);
        // The table-4 lift scales the hinge moment by |Z_ds| / (rho A_s C_s) = 17.2.
        let mut act = SternPlaneActuator::flagship();
        act.lift = HingeLift::table4();
        let ratio = act.hinge_moment(8.0, 0.1, 0.01, 0.3) / c.hinge_moment(8.0, 0.1, 0.01, 0.3);
        assert!(
            (ratio - 1.58e5 / (1010.0 * 3.0 * c.lift_slope())).abs() < 1e-9,
            "{ratio}"
        );
    }

    #[test]
    fn emergency_surfacing_reaches_the_surface_bow_up() {
        let config = ManeuverConfig::default();
        let r = run(
            &Scenario::EmergencySurfacing(EmergencySurfacing::default()),
            &config,
            &mut |_| {},
        )
        .unwrap();
        let t = r.surfaced_at_s.expect("surfaced");
        assert!(t > 10.0 && t < 400.0, "{t}");
        let last = r.samples.last().unwrap();
        assert!(last.depth.abs() < 1e-3, "{}", last.depth);
        assert!(
            (last.pitch - 15.0 * DEG).abs() < 2.0 * DEG,
            "{}",
            last.pitch
        );
    }

    #[test]
    fn tighter_tolerances_change_little() {
        let mut config = ManeuverConfig::default();
        let scenario = Scenario::FullSweep(FullSweep::default());
        let a = run(&scenario, &config, &mut |_| {}).unwrap();
        config.tolerances.rtol *= 0.1;
        config.tolerances.atol *= 0.1;
        let b = run(&scenario, &config, &mut |_| {}).unwrap();
        assert!((a.energy_j / b.energy_j - 1.0).abs() < 1e-4);
        assert!((a.peak_power_w / b.peak_power_w - 1.0).abs() < 1e-3);
    }
}
