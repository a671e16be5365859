//! Filter prototypes as characteristic functions, their ladders, and the frequency
//! transformations.
//!
//! A low-pass prototype of order `n` is given by its characteristic function `K = F / P`
//! (Belevitch): `|t(jw)|^2 = 1 / (1 + |K(jw)|^2)` is the transducer gain, `F` the reflection and
//! `P` the transmission polynomial, and `E`, the Hurwitz factor of `E E* = F F* + P P*`, its
//! denominator. Every prototype here is normalized to the band edge `w = 1`:
//!
//! | family | `F F*` | `P` | at `w = 1` |
//! | --- | --- | --- | --- |
//! | Butterworth | `(-s^2)^n` | `1` | `|K|^2 = 1` (3 dB) |
//! | Chebyshev I | `e^2 T_n(w)^2` | `1` | `|K|^2 = e^2`, `e^2 = 10^(Ap/10) - 1` |
//! | Chebyshev II | `k (-s^2)^n` | `prod (s^2 + 1/cos^2((2i-1) pi / 2n))` | `|K|^2 = 10^(As/10) - 1` (stopband edge) |
//! | elliptic | `k s^r prod (s^2 + z_i^2)` times its reflection | `prod (s^2 + p_i^2)` | `|K|^2 = e_p^2` (passband edge) |
//!
//! (`w^2 = -s^2`; the elliptic zeros and poles from [`super::elliptic::design`]). `F F*` and `P`
//! are exact rationals: `T_n` has integer coefficients; `e^2` and the zeros of Chebyshev II and
//! elliptic prototypes are computed in `f64` and converted exactly (the one rounding of the
//! design, stated). `E` is the spectral factor of [`super::spectral`] (rounded once, unless it
//! turns out exact). The Bessel prototype is the reverse Bessel polynomial `theta_n(s)` (integer
//! coefficients; group delay 1 at `w = 0`), `t = theta_n(0) / theta_n(s)`, exact.
//!
//! Between `R1` and `R2` the ladder is transparent at `w = 0`, so `H(0) = R2 / (R1 + R2)`:
//! `H = (R2 / (R1 + R2)) (E(0) / P(0)) P / E`, and the reflection is `q = F F* + (1 - K') P P*`
//! with `K' = 4 R1 R2 / ((R1 + R2)^2 t(0)^2)`, which must be at most 1: an even-order Chebyshev
//! I or elliptic response (`t(0)^2 = 1/(1 + e^2)`) needs unequal terminations.
//!
//! The transformations map each element (`w0`, `B` rational): low-pass to high-pass
//! `s -> wc/s` (`L -> C = 1/(wc L)`), band-pass `s -> (s^2 + w0^2)/(B s)` (`L -> L/B` in series
//! with `C = B/(w0^2 L)`, `C -> C/B` in parallel with `L = B/(w0^2 C)`), band-stop
//! `s -> B s/(s^2 + w0^2)` (`L -> L B/w0^2` in parallel with `C = 1/(B L)`, `C -> L = 1/(B C)` in
//! series with `C B/w0^2`); the transfer is transformed by the same substitution and the final
//! ladder is verified against it.

use super::{
    factor_reflection, realize_with, scale_exponent, spectral, transmission_zeros, verify_ladder,
    DarlingtonError, Half, Ladder, TwoPortOptions, TwoPortRealization,
};
use crate::number::{rat, rational_from_f64, rational_to_f64, Rational};
use crate::poly::{Poly, RationalFunction};
use crate::realization::{ElementKind, Network};
use num_bigint::BigInt;
use num_traits::{One, Signed, Zero};

type P = Poly<Rational>;
type Rf = RationalFunction<Rational>;

/// The approximation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Family {
    /// Maximally flat magnitude.
    Butterworth,
    /// Equal ripple in the passband.
    Chebyshev1,
    /// Equal ripple in the stopband (inverse Chebyshev).
    Chebyshev2,
    /// Equal ripple in both bands (Cauer).
    Elliptic,
    /// Maximally flat group delay.
    Bessel,
}

impl Family {
    /// The name.
    pub fn name(self) -> &'static str {
        match self {
            Family::Butterworth => "butterworth",
            Family::Chebyshev1 => "chebyshev1",
            Family::Chebyshev2 => "chebyshev2",
            Family::Elliptic => "elliptic",
            Family::Bessel => "bessel",
        }
    }
}

/// A low-pass prototype specification.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct PrototypeSpec {
    /// The approximation.
    pub family: Family,
    /// The order.
    pub order: usize,
    /// Passband ripple in dB (Chebyshev I, elliptic).
    pub ripple_db: f64,
    /// Stopband attenuation in dB (Chebyshev II, elliptic).
    pub stop_db: f64,
}

/// The band of the final filter.
#[derive(Debug, Clone, PartialEq)]
pub enum Band {
    /// Low-pass with edge `wc` (rad/s).
    Lowpass(Rational),
    /// High-pass with edge `wc`.
    Highpass(Rational),
    /// Band-pass with center `w0` (given as `w0^2`) and bandwidth `B`.
    Bandpass {
        /// `w0^2`.
        w0_squared: Rational,
        /// `B`.
        bandwidth: Rational,
    },
    /// Band-stop with center `w0^2` and bandwidth `B`.
    Bandstop {
        /// `w0^2`.
        w0_squared: Rational,
        /// `B`.
        bandwidth: Rational,
    },
}

/// A normalized low-pass prototype.
#[derive(Debug, Clone, PartialEq)]
pub struct Prototype {
    /// What it is.
    pub spec: PrototypeSpec,
    /// `F(s) F(-s)`.
    pub ff: P,
    /// `P(s)` (even).
    pub p: P,
    /// `E(s)`, Hurwitz.
    pub e: P,
    /// Whether `E E* = F F* + P P*` exactly.
    pub e_exact: bool,
    /// The roundings made.
    pub rounding: Vec<String>,
}

impl Prototype {
    /// The transducer function `t = c P / E` with `t(0) = sqrt(P(0)^2 / E(0)^2)`... as the
    /// exact `P(s) / E(s)` (its peak is 1 to the rounding of `E`).
    pub fn transfer(&self) -> Rf {
        Rf::new(self.p.clone(), self.e.clone()).expect("E is not zero")
    }
}

fn f64_rational(x: f64, name: &'static str) -> Result<Rational, DarlingtonError> {
    rational_from_f64(x).map_err(|_| DarlingtonError::Parameter {
        name,
        reason: format!("{x} is not finite"),
    })
}

/// `T_n(w)` as the real polynomial `F(s)` with `F(jw) = j^n T_n(w)`, scaled to be monic.
fn chebyshev_reflection(n: usize) -> P {
    // T_0 = 1, T_1 = w, T_(k+1) = 2 w T_k - T_(k-1), integers, ascending.
    let mut t0: Vec<BigInt> = vec![BigInt::one()];
    let mut t1: Vec<BigInt> = vec![BigInt::zero(), BigInt::one()];
    if n == 0 {
        return P::one();
    }
    for _ in 1..n {
        let mut t2 = vec![BigInt::zero(); t1.len() + 1];
        for (k, c) in t1.iter().enumerate() {
            t2[k + 1] += c * 2;
        }
        for (k, c) in t0.iter().enumerate() {
            t2[k] -= c;
        }
        t0 = t1;
        t1 = t2;
    }
    let lead = Rational::from_integer(BigInt::one() << (n - 1));
    P::from_ascending(
        t1.iter()
            .enumerate()
            .map(|(k, c)| {
                if (n - k) % 2 == 1 || c.is_zero() {
                    Rational::zero()
                } else {
                    let sign = if ((n - k) / 2) % 2 == 1 { -1 } else { 1 };
                    Rational::from_integer(c * sign) / &lead
                }
            })
            .collect(),
    )
}

/// The reverse Bessel polynomial `theta_n`.
pub fn bessel_polynomial(n: usize) -> P {
    let fact = |k: usize| (1..=k).fold(BigInt::one(), |a, b| a * b);
    P::from_ascending(
        (0..=n)
            .map(|k| {
                let num = fact(2 * n - k);
                let den = (BigInt::one() << (n - k)) * fact(k) * fact(n - k);
                Rational::new(num, den)
            })
            .collect(),
    )
}

fn even_from_squares(u: &[Rational]) -> P {
    u.iter().fold(P::one(), |acc, x| {
        acc * P::from_ascending(vec![x.clone(), Rational::zero(), Rational::one()])
    })
}

/// `p(j)` for an even or odd real polynomial: the magnitude squared `|p(j)|^2`.
fn mag2_at_j(p: &P) -> Rational {
    let (a, b) = crate::realization::mod_s2_plus(p, &Rational::one());
    &a * &a + &b * &b
}

/// The normalized prototype of `spec` (see the module documentation).
pub fn prototype(spec: &PrototypeSpec) -> Result<Prototype, DarlingtonError> {
    let n = spec.order;
    if n == 0 || n > crate::limits::MAX_LADDER_ORDER {
        return Err(DarlingtonError::Parameter {
            name: "n",
            reason: format!(
                "the order must be 1 to {} (cauer::limits::MAX_LADDER_ORDER); it is {n}",
                crate::limits::MAX_LADDER_ORDER
            ),
        });
    }
    let needs_ripple = matches!(spec.family, Family::Chebyshev1 | Family::Elliptic);
    let needs_stop = matches!(spec.family, Family::Chebyshev2 | Family::Elliptic);
    if needs_ripple && !(spec.ripple_db > 0.0 && spec.ripple_db.is_finite()) {
        return Err(DarlingtonError::Parameter {
            name: "ripple_db",
            reason: format!(
                "the passband ripple must be positive and finite (it is {}); 0.5 is usual",
                spec.ripple_db
            ),
        });
    }
    if needs_stop && !(spec.stop_db > 0.0 && spec.stop_db.is_finite()) {
        return Err(DarlingtonError::Parameter {
            name: "stop_db",
            reason: format!(
                "the stopband attenuation must be positive and finite (it is {}); 40 is usual",
                spec.stop_db
            ),
        });
    }
    if spec.family == Family::Elliptic && spec.stop_db <= spec.ripple_db {
        return Err(DarlingtonError::Parameter {
            name: "stop_db",
            reason: format!(
                "the stopband attenuation ({} dB) must exceed the passband ripple ({} dB)",
                spec.stop_db, spec.ripple_db
            ),
        });
    }
    let mut rounding = Vec::new();
    let sn = P::monomial(Rational::one(), n);
    let (f_unit, p_unit, kappa) = match spec.family {
        Family::Bessel => {
            let e = bessel_polynomial(n);
            return Ok(Prototype {
                spec: *spec,
                ff: P::zero(),
                p: P::constant(e.coeff(0)),
                e,
                e_exact: true,
                rounding,
            });
        }
        Family::Butterworth => (sn, P::one(), Rational::one()),
        Family::Chebyshev1 => {
            let ep2 = f64_rational(10f64.powf(spec.ripple_db / 10.0) - 1.0, "ripple_db")?;
            rounding.push(format!(
                "e^2 = 10^(ripple_db/10) - 1 = {} (the nearest f64, taken exactly)",
                crate::number::fmt_value(&ep2)
            ));
            let f = chebyshev_reflection(n);
            let k = &ep2 / mag2_at_j(&f);
            (f, P::one(), k)
        }
        Family::Chebyshev2 => {
            let es2 = f64_rational(10f64.powf(spec.stop_db / 10.0) - 1.0, "stop_db")?;
            let mut u = Vec::new();
            for i in 1..=n {
                if 2 * i - 1 == n {
                    continue;
                }
                let c = ((2 * i - 1) as f64 * std::f64::consts::PI / (2 * n) as f64).cos();
                if i <= n / 2 {
                    u.push(f64_rational(1.0 / (c * c), "zeros")?);
                }
            }
            rounding.push(format!(
                "10^(stop_db/10) - 1 and the transmission zeros 1/cos^2((2i-1) pi/2n) computed in f64 and taken exactly ({} zeros)",
                u.len()
            ));
            let p = even_from_squares(&u);
            let k = &es2 * mag2_at_j(&p) / mag2_at_j(&sn);
            (sn, p, k)
        }
        Family::Elliptic => {
            let d = super::elliptic::design(n, spec.ripple_db, spec.stop_db);
            let zr: Vec<Rational> = d
                .reflection_zeros
                .iter()
                .map(|z| f64_rational(z * z, "zeros"))
                .collect::<Result<_, _>>()?;
            let zt: Vec<Rational> = d
                .transmission_zeros
                .iter()
                .map(|z| f64_rational(z * z, "zeros"))
                .collect::<Result<_, _>>()?;
            let ep2 = f64_rational(d.ep2, "ripple_db")?;
            rounding.push(format!(
                "the elliptic design (selectivity k = {}, reflection and transmission zeros, e_p^2) computed in f64 and taken exactly",
                crate::number::format_f64(d.k, 12)
            ));
            let f = P::monomial(Rational::one(), n % 2) * even_from_squares(&zr);
            let p = even_from_squares(&zt);
            let k = &ep2 * mag2_at_j(&p) / mag2_at_j(&f);
            (f, p, k)
        }
    };
    let ff = (f_unit.clone() * f_unit.reflect()).scale(&kappa);
    let ee = &ff + &(p_unit.clone() * p_unit.clone());
    let qx = ee.even_in_square_root();
    let h = spectral::half_plane_factor(&qx, Half::Left).map_err(DarlingtonError::Spectral)?;
    let em = h.poly.clone();
    let c2 = ee.leading() / (em.clone() * em.reflect()).leading();
    let (c, c_exact) = spectral::sqrt_rational(&c2);
    let e = em.scale(&c);
    let e_exact = c_exact && (e.clone() * e.reflect()) == ee;
    if !e_exact {
        rounding.push(format!(
            "E, the Hurwitz factor of F F* + P P*: {}",
            h.rounding()
        ));
    }
    Ok(Prototype {
        spec: *spec,
        ff,
        p: p_unit,
        e,
        e_exact,
        rounding,
    })
}

/// The ladder of a normalized prototype between `R1` and `R2` (band edge `w = 1`), with the
/// gain at which the ladder is transparent at `w = 0` (`H(0) = R2 / (R1 + R2)`).
pub fn realize_prototype(
    proto: &Prototype,
    source: &Rational,
    load: &Rational,
    options: &TwoPortOptions,
) -> Result<TwoPortRealization, DarlingtonError> {
    realize_prototype_with_gain(proto, None, source, load, options)
}

/// The ladder of `H = K t(s)` for the normalized prototype `t = P / E` (peak 1) and a gain
/// `K` (`None`: the gain at which the ladder is transparent at `w = 0`). The reflection is
/// `q = F F* + (1 - 4 (R1/R2) K^2) P P*` from the prototype's exact `F F*` (`E E* = F F* + P P*`),
/// so a rounded `E` does not move the reflection zeros off the axis.
pub fn realize_prototype_with_gain(
    proto: &Prototype,
    gain: Option<&Rational>,
    source: &Rational,
    load: &Rational,
    options: &TwoPortOptions,
) -> Result<TwoPortRealization, DarlingtonError> {
    let spec = proto.spec;
    match realize_gain(proto, gain, source, load, options) {
        Err(e @ (DarlingtonError::NegativeElement { .. } | DarlingtonError::Extraction(_)))
            if spec.family == Family::Chebyshev2 && spec.order >= 7 =>
        {
            Err(DarlingtonError::NotALadder {
                reason: format!(
                    "the inverse Chebyshev response of order {} has no ladder by zero shifting from the source end, in any order of its {} finite zeros ({e}): the zeros crowd near the stopband edge, and the classical remedy, extraction from both ends toward the middle, is not implemented; orders 3 and 5 work, and an elliptic response of the same order has a steeper edge",
                    spec.order,
                    (spec.order - 1) / 2
                ),
            })
        }
        other => other,
    }
}

fn realize_gain(
    proto: &Prototype,
    gain: Option<&Rational>,
    source: &Rational,
    load: &Rational,
    options: &TwoPortOptions,
) -> Result<TwoPortRealization, DarlingtonError> {
    super::check_terminations(source, load)?;
    let sum = source + load;
    let scale_h = load / &sum;
    if proto.spec.family == Family::Bessel {
        let k = gain.cloned().unwrap_or(scale_h);
        let h = Rf::new(P::constant(proto.e.coeff(0) * &k), proto.e.clone())
            .expect("theta_n is not zero");
        return super::darlington(&h, source, load, options);
    }
    let p0 = proto.p.coeff(0);
    let pp0 = &p0 * &p0;
    let t0 = &pp0 / (proto.ff.coeff(0) + &pp0);
    let four = Rational::from_integer(4.into());
    if let Some(g) = gain {
        // |H| peaks at K (where F = 0); the terminations allow sqrt(R2 / (4 R1)).
        let kp = &four * source / load * g * g;
        if kp > Rational::one() {
            let peak = rational_to_f64(&g.abs());
            let r1 = rational_to_f64(source);
            return Err(DarlingtonError::GainTooHigh {
                peak,
                omega: 1.0,
                max: (rational_to_f64(load) / (4.0 * r1)).sqrt(),
                min_load: 4.0 * r1 * peak * peak,
            });
        }
        // A ladder whose transmission zeros are all at infinity is transparent at w = 0:
        // H(0) = R2 / (R1 + R2), whatever the response.
        if proto.p.degree_or_zero() == 0 {
            let h0 = rational_to_f64(&(g * &p0 / proto.e.coeff(0)));
            let want = rational_to_f64(&scale_h);
            if (h0 - want).abs() > 1e-12 * want {
                let implied = &four * source * load / (&sum * &sum) / &t0;
                if implied > Rational::one() {
                    // The terminations cannot give this response at any gain.
                    return realize_gain(proto, None, source, load, options);
                }
                let r1 = rational_to_f64(source);
                let mut loads = Vec::new();
                if h0 > 0.0 && h0 < 1.0 {
                    loads.push(r1 * h0 / (1.0 - h0));
                }
                return Err(DarlingtonError::TerminationMismatch {
                    reason: format!(
                        "a ladder whose transmission zeros are all at infinity is transparent at w = 0, so H(0) must be R2/(R1 + R2) = {}; this H has H(0) = {} (scale H by {})",
                        crate::number::format_f64(want, 9),
                        crate::number::format_f64(h0, 9),
                        crate::number::format_f64(want / h0, 9)
                    ),
                    loads,
                });
            }
        }
        let q = &proto.ff + &(proto.p.clone() * proto.p.clone()).scale(&(Rational::one() - &kp));
        let h = Rf::new(proto.p.scale(g), proto.e.clone()).expect("E is not zero");
        let zeros = transmission_zeros(h.num(), h.den())?;
        let lead = proto.e.leading();
        let q = q.scale(&(Rational::one() / (&lead * &lead)));
        let f = factor_reflection(&q, options.reflection_zeros.unwrap_or(Half::Left))?;
        return realize_with(&h, f, zeros, source, load, options, proto.rounding.clone());
    }
    let k = &four * source * load / (&sum * &sum);
    let kp = &k / &t0;
    if kp > Rational::one() {
        // 4 r / (1 + r)^2 = t0^2 for r = R2 / R1.
        let t = rational_to_f64(&t0);
        let root = (1.0 - t).max(0.0).sqrt();
        let r_a = (2.0 - t + 2.0 * root) / t;
        let r1 = rational_to_f64(source);
        return Err(DarlingtonError::TerminationMismatch {
            reason: format!(
                "an even-order {} response has |t(0)|^2 = {} < 1, but a ladder is transparent at w = 0, so R2/R1 must be {} or its inverse (these terminations need more gain than the source can give)",
                proto.spec.family.name(),
                crate::number::format_f64(t, 9),
                crate::number::format_f64(r_a, 9)
            ),
            loads: vec![r1 * r_a, r1 / r_a],
        });
    }
    let q = &proto.ff + &(proto.p.clone() * proto.p.clone()).scale(&(Rational::one() - &kp));
    let hc = &scale_h * proto.e.coeff(0) / &p0;
    let h = Rf::new(proto.p.scale(&hc), proto.e.clone()).expect("E is not zero");
    let zeros = transmission_zeros(h.num(), h.den())?;
    // `h` is in normal form (monic denominator E / lead(E)); F must pair with that denominator.
    let lead = proto.e.leading();
    let q = q.scale(&(Rational::one() / (&lead * &lead)));
    let f = factor_reflection(&q, options.reflection_zeros.unwrap_or(Half::Left))?;
    let _ = scale_exponent;
    realize_with(&h, f, zeros, source, load, options, proto.rounding.clone())
}

/// Substitutes `s -> a(s) / b(s)` into `h`.
pub fn substitute(h: &Rf, a: &P, b: &P) -> Rf {
    let m = h.num().degree_or_zero().max(h.den().degree_or_zero());
    let sub = |p: &P| {
        let mut acc = P::zero();
        for (k, c) in p.ascending().iter().enumerate() {
            if c.is_zero() {
                continue;
            }
            acc = acc + (a.pow(k as u32) * b.pow((m - k) as u32)).scale(c);
        }
        acc
    };
    Rf::new(sub(h.num()), sub(h.den())).expect("a substitution of a nonzero function is not zero")
}

fn map_elements(n: &Network, f: &dyn Fn(ElementKind, &Rational) -> Network) -> Network {
    match n {
        Network::Element(e) => f(e.kind, &e.value),
        Network::Series(v) => Network::series(v.iter().map(|x| map_elements(x, f)).collect()),
        Network::Parallel(v) => Network::parallel(v.iter().map(|x| map_elements(x, f)).collect()),
        Network::Brune(b) => Network::Brune(b.clone()),
    }
}

/// The substitution `(a, b)` of a band (`s -> a/b` maps the prototype onto it).
pub fn band_substitution(band: &Band) -> (P, P) {
    let s = P::monomial(Rational::one(), 1);
    match band {
        Band::Lowpass(wc) => (s, P::constant(wc.clone())),
        Band::Highpass(wc) => (P::constant(wc.clone()), s),
        Band::Bandpass {
            w0_squared,
            bandwidth,
        } => (
            P::from_ascending(vec![w0_squared.clone(), Rational::zero(), Rational::one()]),
            s.scale(bandwidth),
        ),
        Band::Bandstop {
            w0_squared,
            bandwidth,
        } => (
            s.scale(bandwidth),
            P::from_ascending(vec![w0_squared.clone(), Rational::zero(), Rational::one()]),
        ),
    }
}

/// The prototype ladder mapped onto `band` and scaled to the source impedance `r1` (the
/// prototype's source is 1).
pub fn transform_ladder(ladder: &Ladder, band: &Band, r1: &Rational) -> Ladder {
    let one = Rational::one();
    let f = |kind: ElementKind, a: &Rational| -> Network {
        match (band, kind) {
            (_, ElementKind::Resistance) => Network::r(a.clone()),
            (Band::Lowpass(wc), ElementKind::Inductance) => Network::l(a / wc),
            (Band::Lowpass(wc), ElementKind::Capacitance) => Network::c(a / wc),
            (Band::Highpass(wc), ElementKind::Inductance) => Network::c(&one / (a * wc)),
            (Band::Highpass(wc), ElementKind::Capacitance) => Network::l(&one / (a * wc)),
            (
                Band::Bandpass {
                    w0_squared: w2,
                    bandwidth: b,
                },
                ElementKind::Inductance,
            ) => Network::series(vec![Network::l(a / b), Network::c(b / (a * w2))]),
            (
                Band::Bandpass {
                    w0_squared: w2,
                    bandwidth: b,
                },
                ElementKind::Capacitance,
            ) => Network::parallel(vec![Network::c(a / b), Network::l(b / (a * w2))]),
            (
                Band::Bandstop {
                    w0_squared: w2,
                    bandwidth: b,
                },
                ElementKind::Inductance,
            ) => Network::parallel(vec![Network::l(a * b / w2), Network::c(&one / (a * b))]),
            (
                Band::Bandstop {
                    w0_squared: w2,
                    bandwidth: b,
                },
                ElementKind::Capacitance,
            ) => Network::series(vec![Network::l(&one / (a * b)), Network::c(a * b / w2)]),
        }
    };
    let mapped = Ladder {
        source: ladder.source.clone(),
        arms: ladder
            .arms
            .iter()
            .map(|arm| super::Arm {
                placement: arm.placement,
                branch: map_elements(&arm.branch, &f),
            })
            .collect(),
        load: ladder.load.clone(),
    };
    mapped.scaled(r1, &(&one / r1), r1)
}

/// A filter: the prototype of `spec` realized between `source` and `load`, mapped onto `band`,
/// verified against the transformed transfer.
pub fn design_ladder(
    spec: &PrototypeSpec,
    band: &Band,
    source: &Rational,
    load: &Rational,
    options: &TwoPortOptions,
) -> Result<TwoPortRealization, DarlingtonError> {
    design_ladder_with_gain(spec, band, None, source, load, options)
}

/// [`design_ladder`] of `K t(s)` for a given gain `K` ([`realize_prototype_with_gain`]).
pub fn design_ladder_with_gain(
    spec: &PrototypeSpec,
    band: &Band,
    gain: Option<&Rational>,
    source: &Rational,
    load: &Rational,
    options: &TwoPortOptions,
) -> Result<TwoPortRealization, DarlingtonError> {
    super::check_terminations(source, load)?;
    let check_pos = |x: &Rational, name: &'static str| {
        if x.is_positive() {
            Ok(())
        } else {
            Err(DarlingtonError::Parameter {
                name,
                reason: format!("must be positive (it is {})", crate::number::fmt_value(x)),
            })
        }
    };
    match band {
        Band::Lowpass(w) | Band::Highpass(w) => check_pos(w, "wc")?,
        Band::Bandpass {
            w0_squared,
            bandwidth,
        }
        | Band::Bandstop {
            w0_squared,
            bandwidth,
        } => {
            check_pos(w0_squared, "w0")?;
            check_pos(bandwidth, "bandwidth")?;
        }
    }
    let proto = prototype(spec)?;
    let normalized = realize_prototype_with_gain(&proto, gain, &rat(1), &(load / source), options)?;
    let (a, b) = band_substitution(band);
    let h = substitute(&normalized.transfer, &a, &b);
    let ladder = transform_ladder(&normalized.ladder, band, source);
    let rounded = !normalized.rounding.is_empty();
    let verification = verify_ladder(&ladder, h.num(), h.den(), rounded)?;
    let mut notes = normalized.notes.clone();
    notes.push(format!(
        "the {} prototype of order {} (band edge 1, source 1) realized, then mapped onto the band and scaled to the source {}",
        spec.family.name(),
        spec.order,
        crate::number::fmt_value(source)
    ));
    let zeros = transmission_zeros(h.num(), h.den()).unwrap_or_default();
    Ok(TwoPortRealization {
        transfer: h,
        ladder,
        reflection: normalized.reflection,
        reflection_zeros: normalized.reflection_zeros,
        zeros,
        g_values: normalized.g_values,
        verification,
        rounding: normalized.rounding,
        notes,
    })
}
