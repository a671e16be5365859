//! Spectral factors in high precision: the half-plane factor of an even polynomial.
//!
//! Given a square-free polynomial `g(x)` with rational coefficients, `g(0) != 0` and no root on
//! the closed negative real axis, the even polynomial `q(s) = g(s^2)` has `2 m` simple roots in
//! `+-` pairs, none on the imaginary axis (`m = deg g`). Its *left* factor is the monic
//! `F(s) = prod (s - s_j)` over the `m` roots with `Re s_j < 0` (Hurwitz), its *right* factor the
//! product over the others; either satisfies `F(s) F(-s) = (-1)^m q(s) / lead(g)`.
//!
//! The roots are found in `f64` (the companion matrix of [`crate::poly::roots`]), then refined
//! together by the Weierstrass (Durand-Kerner) iteration in fixed-point complex arithmetic on big
//! integers with [`WORK_BITS`] fractional bits, after the change of variable `s = sigma t` with
//! `sigma` a power of two near the roots' geometric mean, so that every root is of order one.
//! The product of the chosen roots is formed in the same arithmetic and each coefficient of the
//! scaled factor is rounded once to a multiple of `2^-ROUND_BITS`; the change of variable back
//! multiplies by powers of two, exactly. The result is therefore an exact rational polynomial
//! whose coefficients are the true ones to a relative error of about `2^-ROUND_BITS` in the
//! frequency scale `sigma` (the only rounding; it is stated by [`HalfPlaneFactor::rounding`]).

use crate::number::Rational;
use crate::poly::Poly;
use num_bigint::BigInt;
use num_complex::Complex64;
use num_traits::{FromPrimitive, One, Signed, ToPrimitive, Zero};

type P = Poly<Rational>;

/// Fractional bits of the working arithmetic.
pub const WORK_BITS: u32 = 384;
/// Fractional bits kept in each coefficient of the scaled factor.
pub const ROUND_BITS: u32 = 256;
/// At most this many Weierstrass sweeps.
const MAX_SWEEPS: usize = 200;

/// Which roots a factor takes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Half {
    /// The roots with negative real part (a Hurwitz, minimum-phase factor).
    Left,
    /// The roots with positive real part.
    Right,
}

impl Half {
    /// `left` or `right`.
    pub fn name(self) -> &'static str {
        match self {
            Half::Left => "left",
            Half::Right => "right",
        }
    }
}

/// The factor and how it was rounded.
#[derive(Debug, Clone, PartialEq)]
pub struct HalfPlaneFactor {
    /// The monic factor `F(s)`.
    pub poly: P,
    /// The frequency scale `sigma = 2^exponent` of the rounding.
    pub scale_exponent: i64,
}

impl HalfPlaneFactor {
    /// The rounding in words.
    pub fn rounding(&self) -> String {
        format!(
            "coefficients of F(sigma t)/sigma^{} rounded to multiples of 2^-{ROUND_BITS} (sigma = 2^{}), after roots refined with {WORK_BITS} fractional bits",
            self.poly.degree_or_zero(),
            self.scale_exponent
        )
    }
}

/// Why a factor could not be formed.
#[derive(Debug, Clone, PartialEq)]
pub enum SpectralError {
    /// The refinement did not converge (roots too close together for the working precision).
    NoConvergence,
    /// A root lies on (or too near) the imaginary axis.
    RootOnAxis {
        /// The root, in `f64`.
        root: Complex64,
    },
}

impl std::fmt::Display for SpectralError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SpectralError::NoConvergence => write!(
                f,
                "the roots could not be separated at {WORK_BITS} bits (roots too close together)"
            ),
            SpectralError::RootOnAxis { root } => write!(
                f,
                "a root at {} lies on the imaginary axis, so no half-plane factor exists",
                crate::number::complex_text(*root)
            ),
        }
    }
}

/// A complex number in fixed point: `(re + j im) / 2^WORK_BITS`.
#[derive(Debug, Clone, PartialEq)]
struct Fx {
    re: BigInt,
    im: BigInt,
}

impl Fx {
    fn zero() -> Fx {
        Fx {
            re: BigInt::zero(),
            im: BigInt::zero(),
        }
    }
    fn one() -> Fx {
        Fx {
            re: BigInt::one() << WORK_BITS,
            im: BigInt::zero(),
        }
    }
    fn from_c64(z: Complex64) -> Fx {
        let f = |x: f64| BigInt::from_f64(x * 2f64.powi(WORK_BITS as i32)).unwrap_or_default();
        Fx {
            re: f(z.re),
            im: f(z.im),
        }
    }
    fn from_rational(r: &Rational) -> Fx {
        Fx {
            re: (r.numer() << WORK_BITS) / r.denom(),
            im: BigInt::zero(),
        }
    }
    fn to_c64(&self) -> Complex64 {
        let f = |x: &BigInt| {
            let bits = x.bits() as i64;
            let shift = (bits - 60).max(0);
            let top = (x >> shift as usize).to_f64().unwrap_or(0.0);
            top * 2f64.powi((shift - WORK_BITS as i64) as i32)
        };
        Complex64::new(f(&self.re), f(&self.im))
    }
    fn add(&self, o: &Fx) -> Fx {
        Fx {
            re: &self.re + &o.re,
            im: &self.im + &o.im,
        }
    }
    fn sub(&self, o: &Fx) -> Fx {
        Fx {
            re: &self.re - &o.re,
            im: &self.im - &o.im,
        }
    }
    fn mul(&self, o: &Fx) -> Fx {
        Fx {
            re: (&self.re * &o.re - &self.im * &o.im) >> WORK_BITS,
            im: (&self.re * &o.im + &self.im * &o.re) >> WORK_BITS,
        }
    }
    fn div(&self, o: &Fx) -> Option<Fx> {
        let d = &o.re * &o.re + &o.im * &o.im;
        if d.is_zero() {
            return None;
        }
        let re = &self.re * &o.re + &self.im * &o.im;
        let im = &self.im * &o.re - &self.re * &o.im;
        Some(Fx {
            re: (re << WORK_BITS) / &d,
            im: (im << WORK_BITS) / &d,
        })
    }
    /// `log2` of the larger component's magnitude in fixed-point units (0 for zero).
    fn bits(&self) -> u64 {
        self.re.bits().max(self.im.bits())
    }
}

/// The half-plane factor of `g(s^2)` (see the module documentation).
pub fn half_plane_factor(g: &P, half: Half) -> Result<HalfPlaneFactor, SpectralError> {
    let m = g.degree_or_zero();
    if m == 0 {
        return Ok(HalfPlaneFactor {
            poly: P::one(),
            scale_exponent: 0,
        });
    }
    let q = g.in_square();
    let n = 2 * m;
    let guesses = crate::poly::roots(&q.map_f64());
    // The frequency scale: a power of two near the geometric mean of the root magnitudes.
    let mean_log = guesses
        .iter()
        .map(|r| r.norm().max(1e-300).log2())
        .sum::<f64>()
        / n as f64;
    let e = if mean_log.is_finite() {
        mean_log.round() as i64
    } else {
        0
    };
    let e = e.clamp(-2000, 2000);
    let pow2 = |k: i64| -> Rational {
        if k >= 0 {
            Rational::from_integer(BigInt::one() << k as usize)
        } else {
            Rational::new(BigInt::one(), BigInt::one() << (-k) as usize)
        }
    };
    // p(t) = q(sigma t) / (lead(q) sigma^n): monic in t.
    let lead = q.leading() * pow2(e * n as i64);
    let coeffs: Vec<Fx> = q
        .ascending()
        .iter()
        .enumerate()
        .map(|(k, c)| Fx::from_rational(&(c * pow2(e * k as i64) / &lead)))
        .collect();
    let sigma = 2f64.powi(e as i32);
    let mut t: Vec<Fx> = guesses.iter().map(|r| Fx::from_c64(*r / sigma)).collect();
    if t.len() != n {
        return Err(SpectralError::NoConvergence);
    }
    let eval = |z: &Fx| -> Fx {
        let mut acc = Fx::zero();
        for c in coeffs.iter().rev() {
            acc = acc.mul(z).add(c);
        }
        acc
    };
    let target = (WORK_BITS as u64).saturating_sub(WORK_BITS as u64 / 4);
    let mut converged = false;
    for _ in 0..MAX_SWEEPS {
        let mut worst = 0u64;
        for i in 0..n {
            let mut den = Fx::one();
            for j in 0..n {
                if j != i {
                    den = den.mul(&t[i].sub(&t[j]));
                }
            }
            let Some(delta) = eval(&t[i]).div(&den) else {
                return Err(SpectralError::NoConvergence);
            };
            worst = worst.max(delta.bits());
            t[i] = t[i].sub(&delta);
        }
        // The correction is below 2^(-3/4 WORK_BITS): quadratic convergence has reached the
        // working precision after one more sweep.
        if worst + target <= WORK_BITS as u64 {
            converged = true;
            break;
        }
    }
    if !converged {
        return Err(SpectralError::NoConvergence);
    }
    // The roots must be distinct (the iteration keeps them apart when it converges, but check)
    // and off the imaginary axis.
    let axis_margin = WORK_BITS as u64 / 2;
    let mut chosen: Vec<Fx> = Vec::with_capacity(m);
    for (i, z) in t.iter().enumerate() {
        for w in &t[..i] {
            if z.sub(w).bits() + axis_margin <= WORK_BITS as u64 {
                return Err(SpectralError::NoConvergence);
            }
        }
        if z.re.bits() + axis_margin <= WORK_BITS as u64 {
            return Err(SpectralError::RootOnAxis {
                root: z.to_c64() * sigma,
            });
        }
        let left = z.re.is_negative();
        if left == (half == Half::Left) {
            chosen.push(z.clone());
        }
    }
    if chosen.len() != m {
        return Err(SpectralError::NoConvergence);
    }
    // prod (t - t_j), ascending, in fixed point.
    let mut prod: Vec<Fx> = vec![Fx::one()];
    for z in &chosen {
        let mut next = vec![Fx::zero(); prod.len() + 1];
        for (k, c) in prod.iter().enumerate() {
            next[k + 1] = next[k + 1].add(c);
            next[k] = next[k].sub(&c.mul(z));
        }
        prod = next;
    }
    let drop = WORK_BITS - ROUND_BITS;
    let half_ulp = BigInt::one() << (drop - 1) as usize;
    let den = BigInt::one() << ROUND_BITS as usize;
    let mut out: Vec<Rational> = Vec::with_capacity(m + 1);
    for (k, c) in prod.iter().enumerate() {
        if k == m {
            out.push(Rational::one());
            break;
        }
        let r = (&c.re + &half_ulp) >> drop as usize;
        out.push(Rational::new(r, den.clone()) * pow2(e * (m - k) as i64));
    }
    Ok(HalfPlaneFactor {
        poly: P::from_ascending(out),
        scale_exponent: e,
    })
}

/// The square root of a positive rational: exact when it is a perfect square, otherwise rounded
/// to a multiple of `2^-ROUND_BITS` of its own binary scale. Returns the root and whether it is
/// exact.
pub fn sqrt_rational(x: &Rational) -> (Rational, bool) {
    let (a, b) = (x.numer().abs(), x.denom().clone());
    let (ra, rb) = (a.sqrt(), b.sqrt());
    if &ra * &ra == a && &rb * &rb == b {
        return (Rational::new(ra, rb), true);
    }
    // sqrt(a/b) = sqrt(a b) / b, scaled by 4^k so that the integer root has ROUND_BITS bits.
    let ab = &a * &b;
    let k = (ROUND_BITS as i64 * 2 - ab.bits() as i64).max(0) as usize / 2 + 1;
    let r = (ab << (2 * k)).sqrt();
    (Rational::new(r, b << k), false)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::{rat, rational_to_f64};

    #[test]
    fn butterworth_polynomial_of_order_three() {
        // g(x) = 1 - x^3: g(s^2) = 1 - s^6 = (1 + 2s + 2s^2 + s^3)(1 - 2s + 2s^2 - s^3) up to sign.
        let g = P::from_ascending(vec![rat(1), rat(0), rat(0), rat(-1)]);
        let f = half_plane_factor(&g, Half::Left).unwrap();
        let c: Vec<f64> = f.poly.ascending().iter().map(rational_to_f64).collect();
        for (x, y) in c.iter().zip([1.0, 2.0, 2.0, 1.0]) {
            assert!((x - y).abs() < 1e-40, "{c:?}");
        }
        // The rounding is tiny: F(s) F(-s) + g(s^2) vanishes to about 2^-190.
        let fm = f.poly.reflect();
        let e = f.poly.clone() * fm - g.in_square();
        assert!(e.norm_inf() < 1e-50);
        let r = half_plane_factor(&g, Half::Right).unwrap();
        assert!((rational_to_f64(&r.poly.coeff(0)) + 1.0).abs() < 1e-40);
    }

    #[test]
    fn square_roots_exact_and_rounded() {
        assert_eq!(
            sqrt_rational(&crate::number::ratio(9, 4)),
            (crate::number::ratio(3, 2), true)
        );
        let (r, exact) = sqrt_rational(&rat(2));
        assert!(!exact);
        let err = &r * &r - rat(2);
        assert!(rational_to_f64(&err).abs() < 1e-55);
    }

    #[test]
    fn a_root_on_the_axis_is_refused() {
        // g(x) = x + 1: s^2 + 1, roots +-j.
        let g = P::from_ascending(vec![rat(1), rat(1)]);
        assert!(matches!(
            half_plane_factor(&g, Half::Left),
            Err(SpectralError::RootOnAxis { .. })
        ));
    }
}
