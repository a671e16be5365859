//! Ocean waves: the Pierson-Moskowitz spectrum, its shaping filter and random-phase realizations.
//!
//! # Spectrum (report eq. 37, corrected)
//! The Pierson-Moskowitz spectrum of a fully developed sea with significant wave height `H_s` (m)
//! is, for the wave frequency `w` (rad/s),
//!
//! ```text
//! S(w) = A w^-5 exp(-B w^-4),   A = 8.1e-3 g^2,   B = 0.0323 g^2 / H_s^2 = 3.11 / H_s^2
//! ```
//!
//! in m^2 s (Fossen 2011, eq. 8.33-8.36). The report's eq. 37 prints `0.0081 g`: the constant is
//! Phillips' `alpha = 8.1e-3` times `g^2` (the units of `S` demand `g^2`), and its `3.109` is
//! Fossen's `0.0323 g^2` at g = 9.81. The zeroth moment is `m0 = A / (4 B)`, which is
//! `H_s^2 / 16` to 0.3 % (with `B = 4 A / H_s^2` it would be exact; we keep Fossen's constant).
//! The peak is at `w_p = (4 B / 5)^(1/4) = 1.256 / sqrt(H_s)` rad/s.
//!
//! # Beaufort number to significant wave height
//! The report derives its spectrum "via a Beaufort number relationship" without giving the
//! relationship. We use the probable wave heights of the WMO Beaufort scale (WMO-No. 558):
//!
//! | Beaufort | 0 | 1   | 2   | 3   | 4   | 5   | 6   | 7   | 8   | 9   | 10  | 11   | 12   |
//! |----------|---|-----|-----|-----|-----|-----|-----|-----|-----|-----|-----|------|------|
//! | H_s (m)  | 0 | 0.1 | 0.2 | 0.6 | 1.0 | 2.0 | 3.0 | 4.0 | 5.5 | 7.0 | 9.0 | 11.5 | 14.0 |
//!
//! The report's shaping filter (eq. 38) peaks at 0.407 rad/s, which is a Pierson-Moskowitz peak
//! for `H_s = 9.5 m`: Beaufort 10 (`H_s = 9 m`, `w_p = 0.419 rad/s`) is the closest entry, and it
//! is our default sea state ([`DEFAULT_BEAUFORT`]).
//!
//! # Shaping filter (report eq. 38)
//! `G(s) = K_n s^2 / (s^4 + a1 s^3 + a2 s^2 + a3 s + a4)` with `K_n = 1.341`, `a1 = 0.641`,
//! `a2 = 0.648`, `a3 = 0.135`, `a4 = 0.0641` (the report's, taken from its ref. \[7\]). Driven by
//! white noise it gives a wave-like process whose power spectrum is `|G(jw)|^2`; the report uses
//! its magnitude as a normalized disturbance shape. The disturbance band of the report is
//! 0.18-1.25 rad/s ([`SEA_STATE_BAND`]).
//!
//! # Random-phase realization
//! A sea surface elevation is synthesized as a sum of `N` cosines,
//!
//! ```text
//! zeta(t) = sum_k a_k cos(w_k t + phi_k),   a_k = sqrt(2 S(w_k) dw),
//! ```
//!
//! with `w_k` drawn uniformly inside `N` equal bins of `[w_lo, w_hi]` (so the signal does not
//! repeat with period `2 pi / dw`) and `phi_k` uniform on `[0, 2 pi)`, both from a seeded
//! SplitMix64 generator ([`SplitMix64`], Steele, Lea and Flood 2014), so a run is reproducible.
//! Its variance tends to `int S dw` over the interval.
//!
//! # References
//! - T. I. Fossen, *Handbook of Marine Craft Hydrodynamics and Motion Control*, Wiley, 2011,
//!   section 8.2.1.
//! - W. J. Pierson and L. Moskowitz, *J. Geophys. Res.* 69 (1964) 5181-5190.
//! - WMO, *Manual on Marine Meteorological Services*, WMO-No. 558, Beaufort scale table.
//! - G. L. Steele, D. Lea and C. H. Flood, "Fast splittable pseudorandom number generators",
//!   OOPSLA 2014 (SplitMix64).
//! - M. Shinozuka, "Simulation of multivariate and multidimensional processes", *J. Acoust. Soc.
//!   Am.* 49 (1971) (random-phase synthesis).

use super::{non_negative, positive, PlantError, TransferFunction};
use num_complex::Complex64;
use std::f64::consts::PI;

/// Acceleration of gravity, m/s^2 (report table 3).
pub const G: f64 = 9.81;

/// The sea-state band of the report (appendix A.3), rad/s.
pub const SEA_STATE_BAND: (f64, f64) = (0.18, 1.25);

/// The default Beaufort number (see the module docs: the report's shaping filter peak).
pub const DEFAULT_BEAUFORT: u32 = 10;

/// Probable significant wave height (m) for Beaufort numbers 0..=12 (WMO-No. 558).
pub const BEAUFORT_HS: [f64; 13] = [
    0.0, 0.1, 0.2, 0.6, 1.0, 2.0, 3.0, 4.0, 5.5, 7.0, 9.0, 11.5, 14.0,
];

/// Phillips' constant of the Pierson-Moskowitz spectrum.
const PHILLIPS: f64 = 8.1e-3;

/// Fossen's constant in `B = 0.0323 g^2 / H_s^2`.
const FOSSEN_B: f64 = 0.0323;

/// The significant wave height (m) for a Beaufort number.
pub fn beaufort_hs(number: u32) -> Result<f64, PlantError> {
    BEAUFORT_HS
        .get(number as usize)
        .copied()
        .ok_or(PlantError::BeaufortOutOfRange { number })
}

/// A Pierson-Moskowitz wave spectrum.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PiersonMoskowitz {
    /// Significant wave height, m (zero for a calm sea).
    pub hs: f64,
    /// Acceleration of gravity, m/s^2.
    pub g: f64,
}

impl PiersonMoskowitz {
    /// A spectrum of significant wave height `hs` (m, >= 0) under gravity `g` (m/s^2).
    pub fn new(hs: f64, g: f64) -> Result<Self, PlantError> {
        Ok(PiersonMoskowitz {
            hs: non_negative("hs", hs)?,
            g: positive("g", g)?,
        })
    }

    /// A spectrum for a Beaufort number (table in the module docs), g = 9.81.
    pub fn from_beaufort(number: u32) -> Result<Self, PlantError> {
        Ok(PiersonMoskowitz {
            hs: beaufort_hs(number)?,
            g: G,
        })
    }

    /// The constant `A = 8.1e-3 g^2`, m^2 s^-4.
    pub fn a(&self) -> f64 {
        PHILLIPS * self.g * self.g
    }

    /// The constant `B = 0.0323 g^2 / H_s^2`, s^-4 (infinite for a calm sea).
    pub fn b(&self) -> f64 {
        FOSSEN_B * self.g * self.g / (self.hs * self.hs)
    }

    /// The spectral density `S(w)` in m^2 s at `w` rad/s (zero for `w <= 0` or a calm sea).
    pub fn density(&self, w: f64) -> f64 {
        if w <= 0.0 || self.hs == 0.0 || !w.is_finite() {
            return 0.0;
        }
        let w4 = w * w * w * w;
        self.a() / (w4 * w) * (-self.b() / w4).exp()
    }

    /// The peak frequency `w_p = (4 B / 5)^(1/4)`, rad/s (infinite for a calm sea).
    pub fn peak_frequency(&self) -> f64 {
        (0.8 * self.b()).powf(0.25)
    }

    /// The variance of the elevation `m0 = A / (4 B)`, m^2.
    pub fn variance(&self) -> f64 {
        if self.hs == 0.0 {
            0.0
        } else {
            self.a() / (4.0 * self.b())
        }
    }

    /// A seeded random-phase realization with `n` components in `[w_lo, w_hi]` rad/s.
    pub fn realization(
        &self,
        n: usize,
        w_lo: f64,
        w_hi: f64,
        seed: u64,
    ) -> Result<WaveRealization, PlantError> {
        let w_lo = positive("w_lo", w_lo)?;
        let w_hi = positive("w_hi", w_hi)?;
        if w_hi <= w_lo {
            return Err(PlantError::InvalidParameter {
                name: "w_hi",
                value: w_hi,
                expected: "greater than w_lo",
            });
        }
        if n == 0 {
            return Err(PlantError::InvalidParameter {
                name: "n",
                value: 0.0,
                expected: "at least 1",
            });
        }
        let mut rng = SplitMix64::new(seed);
        let dw = (w_hi - w_lo) / n as f64;
        let mut omega = Vec::with_capacity(n);
        let mut amplitude = Vec::with_capacity(n);
        let mut phase = Vec::with_capacity(n);
        for k in 0..n {
            let w = w_lo + (k as f64 + rng.next_f64()) * dw;
            omega.push(w);
            amplitude.push((2.0 * self.density(w) * dw).sqrt());
            phase.push(2.0 * PI * rng.next_f64());
        }
        Ok(WaveRealization {
            omega,
            amplitude,
            phase,
        })
    }
}

/// A sum of cosines `sum_k a_k cos(w_k t + phi_k)`.
#[derive(Debug, Clone, PartialEq)]
pub struct WaveRealization {
    /// Component frequencies, rad/s.
    pub omega: Vec<f64>,
    /// Component amplitudes (m for an elevation; any unit after [`WaveRealization::filtered`]).
    pub amplitude: Vec<f64>,
    /// Component phases, rad.
    pub phase: Vec<f64>,
}

impl WaveRealization {
    /// The value at time `t` (s).
    pub fn value(&self, t: f64) -> f64 {
        self.omega
            .iter()
            .zip(&self.amplitude)
            .zip(&self.phase)
            .map(|((w, a), p)| a * (w * t + p).cos())
            .sum()
    }

    /// The time derivative at `t`.
    pub fn rate(&self, t: f64) -> f64 {
        self.omega
            .iter()
            .zip(&self.amplitude)
            .zip(&self.phase)
            .map(|((w, a), p)| -a * w * (w * t + p).sin())
            .sum()
    }

    /// The expected variance `sum_k a_k^2 / 2`.
    pub fn variance(&self) -> f64 {
        self.amplitude.iter().map(|a| a * a / 2.0).sum()
    }

    /// The steady-state output of a linear filter with frequency response `h(w)` driven by this
    /// signal: each component is scaled by `|h(w_k)|` and shifted by `arg h(w_k)`.
    pub fn filtered(&self, h: impl Fn(f64) -> Complex64) -> WaveRealization {
        let mut out = self.clone();
        for k in 0..self.omega.len() {
            let r = h(self.omega[k]);
            out.amplitude[k] *= r.norm();
            out.phase[k] += r.arg();
        }
        out
    }
}

/// The fourth-order wave shaping filter of eq. 38.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShapingFilter {
    /// Gain `K_n`.
    pub kn: f64,
    /// Denominator coefficients `a1..a4` of `s^4 + a1 s^3 + a2 s^2 + a3 s + a4`.
    pub a: [f64; 4],
}

impl ShapingFilter {
    /// A filter with the given gain and denominator; all coefficients finite and positive.
    pub fn new(kn: f64, a: [f64; 4]) -> Result<Self, PlantError> {
        positive("kn", kn)?;
        positive("a1", a[0])?;
        positive("a2", a[1])?;
        positive("a3", a[2])?;
        positive("a4", a[3])?;
        Ok(ShapingFilter { kn, a })
    }

    /// The report's coefficients (eq. 38).
    pub fn report() -> Self {
        ShapingFilter {
            kn: 1.341,
            a: [0.641, 0.648, 0.135, 0.0641],
        }
    }

    /// `G(s)` at a complex point.
    pub fn eval(&self, s: Complex64) -> Complex64 {
        let den = (((s + self.a[0]) * s + self.a[1]) * s + self.a[2]) * s + self.a[3];
        self.kn * s * s / den
    }

    /// `G(jw)`.
    pub fn response(&self, w: f64) -> Complex64 {
        self.eval(Complex64::new(0.0, w))
    }

    /// The frequency of the largest `|G(jw)|` (golden-section search on 0.01-100 rad/s after a
    /// coarse logarithmic scan), rad/s.
    pub fn peak_frequency(&self) -> f64 {
        let mag = |lw: f64| self.response(10f64.powf(lw)).norm();
        let mut best = -2.0;
        for k in 0..=400 {
            let lw = -2.0 + 4.0 * k as f64 / 400.0;
            if mag(lw) > mag(best) {
                best = lw;
            }
        }
        let (mut a, mut b) = (best - 0.01, best + 0.01);
        let r = (5f64.sqrt() - 1.0) / 2.0;
        for _ in 0..60 {
            let c = b - r * (b - a);
            let d = a + r * (b - a);
            if mag(c) > mag(d) {
                b = d;
            } else {
                a = c;
            }
        }
        10f64.powf((a + b) / 2.0)
    }

    /// The filter as a transfer function (descending coefficients).
    pub fn transfer_function(&self) -> TransferFunction {
        TransferFunction {
            num: vec![self.kn, 0.0, 0.0],
            den: vec![1.0, self.a[0], self.a[1], self.a[2], self.a[3]],
        }
    }
}

/// The SplitMix64 pseudo-random generator (Steele, Lea and Flood 2014): tiny, seedable, and
/// good enough for random phases. Not for cryptography.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// A generator from a seed.
    pub fn new(seed: u64) -> Self {
        SplitMix64 { state: seed }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// A uniform number in `[0, 1)` with 53 random bits.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splitmix_matches_reference_output() {
        // First outputs for seed 1234567 of the reference C implementation by Vigna.
        let mut r = SplitMix64::new(1234567);
        assert_eq!(r.next_u64(), 6457827717110365317);
        assert_eq!(r.next_u64(), 3203168211198807973);
    }

    #[test]
    fn spectrum_peak_and_variance() {
        let pm = PiersonMoskowitz::new(3.0, G).unwrap();
        let wp = pm.peak_frequency();
        assert!((wp - 1.2558 / 3f64.sqrt()).abs() < 1e-3, "{wp}");
        // The density is maximal at the peak.
        assert!(pm.density(wp) > pm.density(wp * 1.01));
        assert!(pm.density(wp) > pm.density(wp * 0.99));
        // Trapezoidal integral of S against m0 = A/(4B), and m0 against Hs^2/16 (0.3 %).
        let n = 200_000;
        let (lo, hi) = (0.05, 20.0);
        let h = (hi - lo) / n as f64;
        let integral: f64 = (0..=n)
            .map(|k| {
                let w = lo + k as f64 * h;
                let c = if k == 0 || k == n { 0.5 } else { 1.0 };
                c * pm.density(w)
            })
            .sum::<f64>()
            * h;
        assert!((integral / pm.variance() - 1.0).abs() < 1e-3, "{integral}");
        assert!((pm.variance() / (9.0 / 16.0) - 1.0).abs() < 4e-3);
    }

    #[test]
    fn report_constant_is_fossens() {
        // Eq. 37 prints 3.109 / Hs^2: Fossen's 0.0323 g^2 at g = 9.81.
        let pm = PiersonMoskowitz::new(1.0, G).unwrap();
        assert!((pm.b() - 3.109).abs() < 1e-3);
    }

    #[test]
    fn beaufort_table() {
        assert_eq!(beaufort_hs(10).unwrap(), 9.0);
        assert!(beaufort_hs(13).is_err());
        let calm = PiersonMoskowitz::from_beaufort(0).unwrap();
        assert_eq!(calm.density(0.5), 0.0);
        assert_eq!(calm.variance(), 0.0);
    }

    #[test]
    fn shaping_filter_peaks_in_the_sea_state_band() {
        let f = ShapingFilter::report();
        let wp = f.peak_frequency();
        assert!((wp - 0.407).abs() < 0.002, "{wp}");
        assert!(wp > SEA_STATE_BAND.0 && wp < SEA_STATE_BAND.1);
        // Default sea state peaks near the filter's peak.
        let pm = PiersonMoskowitz::from_beaufort(DEFAULT_BEAUFORT).unwrap();
        assert!((pm.peak_frequency() - wp).abs() < 0.02);
        let tf = f.transfer_function();
        let s = Complex64::new(0.1, 0.7);
        assert!((tf.eval(s) - f.eval(s)).norm() < 1e-12);
    }

    #[test]
    fn realization_is_seeded_and_has_the_spectrum_variance() {
        let pm = PiersonMoskowitz::new(3.0, G).unwrap();
        let a = pm.realization(400, 0.2, 3.0, 7).unwrap();
        let b = pm.realization(400, 0.2, 3.0, 7).unwrap();
        let c = pm.realization(400, 0.2, 3.0, 8).unwrap();
        assert_eq!(a, b);
        assert_ne!(a, c);
        // Time average of zeta^2 over a long window against sum a_k^2 / 2 (ergodic estimate).
        let (n, dt) = (40_000, 0.25);
        let mean_sq: f64 = (0..n).map(|k| a.value(k as f64 * dt).powi(2)).sum::<f64>() / n as f64;
        assert!(
            (mean_sq / a.variance() - 1.0).abs() < 0.1,
            "{mean_sq} {}",
            a.variance()
        );
        // Almost all of the variance lies in [0.2, 3].
        assert!((a.variance() / pm.variance() - 1.0).abs() < 0.05);
        // Numerical derivative against `rate`.
        let t = 12.3;
        let d = (a.value(t + 1e-5) - a.value(t - 1e-5)) / 2e-5;
        assert!((d - a.rate(t)).abs() < 1e-6 * (1.0 + d.abs()));
    }
}
