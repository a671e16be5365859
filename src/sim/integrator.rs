//! Dormand-Prince 5(4): an adaptive explicit Runge-Kutta method with dense output.
//!
//! # Method
//! The seven-stage embedded pair of Dormand and Prince (1980), used in its FSAL form (the last
//! stage of a step is the first of the next): the fifth-order solution propagates, the embedded
//! fourth-order one estimates the local error. The error of a step is measured in the weighted
//! RMS norm
//!
//! ```text
//! err = sqrt( (1/n) sum_i ( e_i / (atol + rtol max(|y0_i|, |y1_i|)) )^2 )
//! ```
//!
//! and a step is accepted when `err <= 1`. The next step is `h * min(10, max(0.2, 0.9 err^-1/5))`
//! (no growth right after a rejection). The initial step follows Hairer, Norsett and Wanner's
//! heuristic (section II.4). Dense output is Hairer's fourth-order continuous extension
//! (`contd5` of `dopri5`), so a solution can be sampled at any time inside an accepted step
//! without shortening the step, and events (sign changes of a function of the state) are
//! located by bisection on it.
//!
//! # Tolerances used in cauer
//! The maneuvers use `rtol = 1e-6`, `atol = 1e-8` on a state scaled to SI units (see
//! [`Tolerances::default`]); with these the results change by less than 1e-4 relative when the
//! tolerances are tightened tenfold (checked in the tests of `sim`). A step never exceeds
//! `h_max` so that short input events (a plane command) are not stepped over.
//!
//! # References
//! - J. R. Dormand and P. J. Prince, "A family of embedded Runge-Kutta formulae", *J. Comput.
//!   Appl. Math.* 6 (1980) 19-26.
//! - E. Hairer, S. P. Norsett and G. Wanner, *Solving Ordinary Differential Equations I*, 2nd ed.,
//!   Springer, 1993, sections II.4-II.6 (step control, dense output, `dopri5`).

use nalgebra::{allocator::Allocator, DefaultAllocator, Dim, OVector};

use super::SimError;

/// Error and step-size controls.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerances {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance.
    pub atol: f64,
    /// Largest step, s.
    pub h_max: f64,
    /// Largest number of attempted steps before giving up.
    pub max_steps: usize,
}

impl Default for Tolerances {
    /// `rtol = 1e-6`, `atol = 1e-8`, `h_max = 0.5 s`, at most 10^6 steps.
    fn default() -> Self {
        Tolerances {
            rtol: 1e-6,
            atol: 1e-8,
            h_max: 0.5,
            max_steps: 1_000_000,
        }
    }
}

/// Counters of one integration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Stats {
    /// Accepted steps.
    pub accepted: usize,
    /// Rejected steps.
    pub rejected: usize,
    /// Right-hand-side evaluations.
    pub evaluations: usize,
}

/// One accepted step with what dense output needs.
#[derive(Debug, Clone)]
pub struct Step<D: Dim>
where
    DefaultAllocator: Allocator<D>,
{
    /// Start of the step.
    pub t0: f64,
    /// End of the step.
    pub t1: f64,
    /// State at `t0`.
    pub y0: OVector<f64, D>,
    /// State at `t1`.
    pub y1: OVector<f64, D>,
    /// Interpolation coefficients (`rcont2..rcont5` of `dopri5`).
    r: [OVector<f64, D>; 4],
}

impl<D: Dim> Step<D>
where
    DefaultAllocator: Allocator<D>,
{
    /// The dense-output state at `t` in `[t0, t1]` (fourth order).
    pub fn interpolate(&self, t: f64) -> OVector<f64, D> {
        let h = self.t1 - self.t0;
        let th = if h == 0.0 { 1.0 } else { (t - self.t0) / h };
        let th1 = 1.0 - th;
        // y0 + th (r2 + th1 (r3 + th (r4 + th1 r5))).
        let mut acc = self.r[3].clone();
        acc *= th1;
        acc += &self.r[2];
        acc *= th;
        acc += &self.r[1];
        acc *= th1;
        acc += &self.r[0];
        acc *= th;
        acc += &self.y0;
        acc
    }
}

/// What an observer tells the integrator after a step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Control {
    /// Go on.
    Continue,
    /// Stop after this step.
    Stop,
}

// Butcher tableau of Dormand-Prince 5(4).
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
// Error coefficients: fifth- minus fourth-order weights.
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
// Dense output coefficients (Hairer's `dopri5`).
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// `y + h (sum_k a_k k_k)`.
fn combine<D: Dim>(
    y: &OVector<f64, D>,
    h: f64,
    terms: &[(f64, &OVector<f64, D>)],
) -> OVector<f64, D>
where
    DefaultAllocator: Allocator<D>,
{
    let mut out = y.clone();
    for (a, k) in terms {
        if *a != 0.0 {
            out.axpy(h * a, *k, 1.0);
        }
    }
    out
}

/// The weighted RMS norm of the module docs.
fn error_norm<D: Dim>(
    e: &OVector<f64, D>,
    y0: &OVector<f64, D>,
    y1: &OVector<f64, D>,
    tol: &Tolerances,
) -> f64
where
    DefaultAllocator: Allocator<D>,
{
    let n = e.len().max(1) as f64;
    let mut sum = 0.0;
    for i in 0..e.len() {
        let sc = tol.atol + tol.rtol * y0[i].abs().max(y1[i].abs());
        sum += (e[i] / sc).powi(2);
    }
    (sum / n).sqrt()
}

/// Integrates `y' = f(t, y)` from `(t0, y0)` to `t_end`, calling `observer` after every accepted
/// step (it may stop the integration). Returns the final step's end state, its time and the
/// counters.
///
/// Fails with [`SimError::StepSizeUnderflow`] if the step falls below `1e-12 |t|` and with
/// [`SimError::TooManySteps`] after `tol.max_steps` attempts; a non-finite derivative is reported
/// as [`SimError::NonFiniteState`].
pub fn integrate<D, F, O>(
    mut f: F,
    t0: f64,
    y0: OVector<f64, D>,
    t_end: f64,
    tol: &Tolerances,
    mut observer: O,
) -> Result<(f64, OVector<f64, D>, Stats), SimError>
where
    D: Dim,
    DefaultAllocator: Allocator<D>,
    F: FnMut(f64, &OVector<f64, D>) -> OVector<f64, D>,
    O: FnMut(&Step<D>) -> Control,
{
    let mut stats = Stats::default();
    let mut t = t0;
    let mut y = y0;
    if t_end <= t0 {
        return Ok((t, y, stats));
    }
    let mut k1 = f(t, &y);
    stats.evaluations += 1;
    let mut h = initial_step(&mut f, t, &y, &k1, t_end - t0, tol, &mut stats);
    let mut last_rejected = false;
    let mut attempts = 0usize;
    while t < t_end {
        attempts += 1;
        if attempts > tol.max_steps {
            return Err(SimError::TooManySteps { t });
        }
        if h < 1e-12 * t.abs().max(1.0) {
            return Err(SimError::StepSizeUnderflow { t });
        }
        let last = t + h >= t_end;
        if last {
            h = t_end - t;
        }
        let k2 = f(t + C2 * h, &combine(&y, h, &[(A21, &k1)]));
        let k3 = f(t + C3 * h, &combine(&y, h, &[(A31, &k1), (A32, &k2)]));
        let k4 = f(
            t + C4 * h,
            &combine(&y, h, &[(A41, &k1), (A42, &k2), (A43, &k3)]),
        );
        let k5 = f(
            t + C5 * h,
            &combine(&y, h, &[(A51, &k1), (A52, &k2), (A53, &k3), (A54, &k4)]),
        );
        let k6 = f(
            t + h,
            &combine(
                &y,
                h,
                &[(A61, &k1), (A62, &k2), (A63, &k3), (A64, &k4), (A65, &k5)],
            ),
        );
        let y1 = combine(
            &y,
            h,
            &[(A71, &k1), (A73, &k3), (A74, &k4), (A75, &k5), (A76, &k6)],
        );
        let k7 = f(t + h, &y1);
        stats.evaluations += 6;
        let e = combine(
            &OVector::<f64, D>::zeros_generic(y.shape_generic().0, nalgebra::U1),
            h,
            &[
                (E1, &k1),
                (E3, &k3),
                (E4, &k4),
                (E5, &k5),
                (E6, &k6),
                (E7, &k7),
            ],
        );
        let err = error_norm(&e, &y, &y1, tol);
        if !err.is_finite() || y1.iter().any(|v| !v.is_finite()) {
            // Treat a non-finite trial as a failed step; shrink hard and retry.
            stats.rejected += 1;
            h *= 0.1;
            last_rejected = true;
            if h < 1e-12 * t.abs().max(1.0) {
                return Err(SimError::NonFiniteState { t });
            }
            continue;
        }
        if err <= 1.0 {
            stats.accepted += 1;
            let ydiff = &y1 - &y;
            let bspl = &k1 * h - &ydiff;
            let r4 = &ydiff - &k7 * h - &bspl;
            let r5 = combine(
                &OVector::<f64, D>::zeros_generic(y.shape_generic().0, nalgebra::U1),
                h,
                &[
                    (D1, &k1),
                    (D3, &k3),
                    (D4, &k4),
                    (D5, &k5),
                    (D6, &k6),
                    (D7, &k7),
                ],
            );
            let t1 = if last { t_end } else { t + h };
            let step = Step {
                t0: t,
                t1,
                y0: y,
                y1: y1.clone(),
                r: [ydiff, bspl, r4, r5],
            };
            let control = observer(&step);
            t = t1;
            y = y1;
            k1 = k7;
            let mut fac = if err == 0.0 {
                10.0
            } else {
                0.9 * err.powf(-0.2)
            };
            fac = fac.clamp(0.2, 10.0);
            if last_rejected {
                fac = fac.min(1.0);
            }
            last_rejected = false;
            h = (h * fac).min(tol.h_max);
            if control == Control::Stop {
                break;
            }
        } else {
            stats.rejected += 1;
            last_rejected = true;
            h *= (0.9 * err.powf(-0.2)).clamp(0.2, 1.0);
        }
    }
    Ok((t, y, stats))
}

/// Hairer, Norsett and Wanner's starting step (section II.4, "automatic step size selection").
fn initial_step<D, F>(
    f: &mut F,
    t: f64,
    y: &OVector<f64, D>,
    k1: &OVector<f64, D>,
    span: f64,
    tol: &Tolerances,
    stats: &mut Stats,
) -> f64
where
    D: Dim,
    DefaultAllocator: Allocator<D>,
    F: FnMut(f64, &OVector<f64, D>) -> OVector<f64, D>,
{
    let n = y.len().max(1) as f64;
    let sc: Vec<f64> = y.iter().map(|v| tol.atol + tol.rtol * v.abs()).collect();
    let norm = |v: &OVector<f64, D>| {
        (v.iter().zip(&sc).map(|(a, s)| (a / s).powi(2)).sum::<f64>() / n).sqrt()
    };
    let d0 = norm(y);
    let d1 = norm(k1);
    let h0 = if d0 < 1e-5 || d1 < 1e-5 {
        1e-6
    } else {
        0.01 * d0 / d1
    };
    let h0 = h0.min(span).min(tol.h_max);
    let y1 = combine(y, h0, &[(1.0, k1)]);
    let k2 = f(t + h0, &y1);
    stats.evaluations += 1;
    let d2 = norm(&(&k2 - k1)) / h0;
    let h1 = if d1.max(d2) <= 1e-15 {
        (h0 * 1e-3).max(1e-6)
    } else {
        (0.01 / d1.max(d2)).powf(0.2)
    };
    (100.0 * h0).min(h1).min(span).min(tol.h_max)
}

/// Integrates and returns the dense-output solution at the given increasing `times` (inside
/// `[t0, t_end]`), with the counters.
pub fn integrate_sampled<D, F>(
    f: F,
    t0: f64,
    y0: OVector<f64, D>,
    times: &[f64],
    tol: &Tolerances,
) -> Result<(Vec<OVector<f64, D>>, Stats), SimError>
where
    D: Dim,
    DefaultAllocator: Allocator<D>,
    F: FnMut(f64, &OVector<f64, D>) -> OVector<f64, D>,
{
    let t_end = times.last().copied().unwrap_or(t0);
    let mut out = Vec::with_capacity(times.len());
    let mut next = 0;
    while next < times.len() && times[next] <= t0 {
        out.push(y0.clone());
        next += 1;
    }
    let (_, _, stats) = integrate(f, t0, y0, t_end, tol, |step| {
        while next < times.len() && times[next] <= step.t1 {
            out.push(step.interpolate(times[next]));
            next += 1;
        }
        Control::Continue
    })?;
    Ok((out, stats))
}

/// Finds where `g` changes sign inside an accepted step (by bisection on the dense output, to
/// `1e-9` of the step), or `None` if it does not.
pub fn locate_event<D, G>(step: &Step<D>, mut g: G) -> Option<f64>
where
    D: Dim,
    DefaultAllocator: Allocator<D>,
    G: FnMut(f64, &OVector<f64, D>) -> f64,
{
    let (mut a, mut b) = (step.t0, step.t1);
    let ga = g(a, &step.y0);
    let gb = g(b, &step.y1);
    if ga == 0.0 {
        return Some(a);
    }
    if ga.signum() == gb.signum() {
        return None;
    }
    let tol = 1e-9 * (b - a).abs().max(1e-12);
    while b - a > tol {
        let m = 0.5 * (a + b);
        let gm = g(m, &step.interpolate(m));
        if gm.signum() == ga.signum() {
            a = m;
        } else {
            b = m;
        }
    }
    Some(0.5 * (a + b))
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DVector, SVector, Vector2};

    /// The harmonic oscillator y'' = -y with y(0) = 1, y'(0) = 0 has y = cos t.
    #[test]
    fn harmonic_oscillator_matches_cos() {
        let tol = Tolerances {
            rtol: 1e-9,
            atol: 1e-12,
            h_max: 10.0,
            max_steps: 100_000,
        };
        let f = |_t: f64, y: &Vector2<f64>| Vector2::new(y[1], -y[0]);
        let times: Vec<f64> = (0..=200).map(|k| k as f64 * 0.1).collect();
        let (ys, stats) = integrate_sampled(f, 0.0, Vector2::new(1.0, 0.0), &times, &tol).unwrap();
        for (t, y) in times.iter().zip(&ys) {
            assert!((y[0] - t.cos()).abs() < 1e-7, "t = {t}: {}", y[0] - t.cos());
            assert!((y[1] + t.sin()).abs() < 1e-7);
        }
        assert!(stats.rejected < stats.accepted / 10, "{stats:?}");
        // At a looser tolerance there are fewer steps than output points: dense output samples.
        let loose = Tolerances {
            rtol: 1e-6,
            atol: 1e-9,
            ..tol
        };
        let (ys, stats) =
            integrate_sampled(f, 0.0, Vector2::new(1.0, 0.0), &times, &loose).unwrap();
        assert!(stats.accepted < times.len(), "{stats:?}");
        for (t, y) in times.iter().zip(&ys) {
            assert!((y[0] - t.cos()).abs() < 1e-4, "t = {t}: {}", y[0] - t.cos());
        }
    }

    /// y' = y cos t, y(0) = 1 has y = exp(sin t); checks the error scales like the tolerance.
    #[test]
    fn error_tracks_tolerance() {
        let mut errors = Vec::new();
        for rtol in [1e-4, 1e-7] {
            let tol = Tolerances {
                rtol,
                atol: rtol * 1e-2,
                h_max: 10.0,
                max_steps: 100_000,
            };
            let f = |t: f64, y: &SVector<f64, 1>| SVector::<f64, 1>::new(y[0] * t.cos());
            let (t, y, _) = integrate(f, 0.0, SVector::<f64, 1>::new(1.0), 20.0, &tol, |_| {
                Control::Continue
            })
            .unwrap();
            assert_eq!(t, 20.0);
            errors.push((y[0] - 20f64.sin().exp()).abs());
        }
        assert!(errors[0] < 1e-3, "{errors:?}");
        assert!(errors[1] < 1e-6, "{errors:?}");
        assert!(errors[1] < errors[0] * 1e-2, "{errors:?}");
    }

    /// Exponential decay with a dynamic vector, and an event at y = 1/2 (t = ln 2).
    #[test]
    fn event_location_on_dense_output() {
        let tol = Tolerances::default();
        let f = |_t: f64, y: &DVector<f64>| -y.clone();
        let mut hit = None;
        integrate(
            f,
            0.0,
            DVector::from_element(1, 1.0),
            5.0,
            &tol,
            |step| match locate_event(step, |_, y| y[0] - 0.5) {
                Some(t) => {
                    hit = Some(t);
                    Control::Stop
                }
                None => Control::Continue,
            },
        )
        .unwrap();
        let t = hit.expect("event");
        assert!((t - 2f64.ln()).abs() < 1e-6, "{t}");
    }

    /// A fifth-order method integrates a quartic polynomial exactly and its dense output too.
    #[test]
    fn polynomial_solution_is_exact() {
        let tol = Tolerances {
            rtol: 1e-3,
            atol: 1e-3,
            h_max: 0.7,
            max_steps: 1000,
        };
        let f = |t: f64, _y: &SVector<f64, 1>| SVector::<f64, 1>::new(4.0 * t * t * t);
        let times = [0.33, 1.0, 1.9, 3.0];
        let (ys, _) = integrate_sampled(f, 0.0, SVector::<f64, 1>::new(0.0), &times, &tol).unwrap();
        for (t, y) in times.iter().zip(&ys) {
            assert!(
                (y[0] - t.powi(4)).abs() < 1e-9 * (1.0 + t.powi(4)),
                "{t}: {}",
                y[0]
            );
        }
    }
}
