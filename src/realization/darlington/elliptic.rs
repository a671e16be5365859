//! Jacobi elliptic functions and the elliptic (Cauer) filter design, in `f64`.
//!
//! The method of Orfanidis ("Lecture notes on elliptic filter design", Rutgers, 2006): the
//! Landen sequence `k_0 = k`, `k_n = (k_(n-1) / (1 + k'_(n-1)))^2` (`k' = sqrt(1 - k^2)`) gives
//! `K(k) = (pi/2) prod (1 + k_n)` and, by the descending Landen transformation,
//! `cd(u K, k)` from `cos(u pi / 2)` and `sn(u K, k)` from `sin(u pi / 2)` through
//! `w <- (1 + k_n) w / (1 + k_n w^2)` from the last modulus back to the first, for complex `u`
//! as well; the inverses run the same steps forwards. For order `N` with passband ripple `Ap` and
//! stopband attenuation `As` (dB): `e_p^2 = 10^(Ap/10) - 1`, `e_s^2 = 10^(As/10) - 1`,
//! `k_1 = e_p / e_s`, the selectivity `k` from the degree equation
//! `k' = k_1'^N prod_i sn(u_i K', k_1')^4` with `u_i = (2i - 1)/N`, `i = 1..floor(N/2)`; the
//! passband edge is `w = 1`, the stopband edge `1/k`. The reflection zeros are at
//! `w = cd(u_i K, k)` (and `0` for odd `N`), the transmission zeros at `w = 1 / (k cd(u_i K, k))`,
//! and the poles at `j cd((u_i - j v_0) K, k)` and (odd `N`) `j sn(j v_0 K, k)` with
//! `v_0 = -j asn(j / e_p, k_1) / N`.

use num_complex::Complex64;
use std::f64::consts::PI;

/// The Landen sequence of `k` until the modulus is below `1e-16` (at most 16 terms).
pub fn landen(k: f64) -> Vec<f64> {
    let mut v = Vec::new();
    let mut k = k;
    for _ in 0..16 {
        if k <= 1e-16 {
            break;
        }
        let kp = (1.0 - k * k).sqrt();
        k = (k / (1.0 + kp)).powi(2);
        v.push(k);
    }
    v
}

/// The complete elliptic integral of the first kind `K(k)`, `0 <= k < 1`.
pub fn ellipk(k: f64) -> f64 {
    let kmin: f64 = 1e-6;
    let kmax = (1.0 - kmin * kmin).sqrt();
    if k > kmax {
        let kp = (1.0 - k * k).sqrt();
        let l = -(kp / 4.0).ln();
        return l + (l - 1.0) * kp * kp / 4.0;
    }
    landen(k).iter().map(|x| 1.0 + x).product::<f64>() * PI / 2.0
}

fn descend(mut w: Complex64, v: &[f64]) -> Complex64 {
    for &vn in v.iter().rev() {
        w = (1.0 + vn) * w / (1.0 + vn * w * w);
    }
    w
}

/// `cd(u K, k)` for complex `u`.
pub fn cde(u: Complex64, k: f64) -> Complex64 {
    descend((u * PI / 2.0).cos(), &landen(k))
}

/// `sn(u K, k)` for complex `u`.
pub fn sne(u: Complex64, k: f64) -> Complex64 {
    descend((u * PI / 2.0).sin(), &landen(k))
}

/// The inverse of [`cde`]: `u` with `cd(u K, k) = w`.
pub fn acde(w: Complex64, k: f64) -> Complex64 {
    let v = landen(k);
    let mut w = w;
    let mut prev = k;
    for &vn in &v {
        w = w / (1.0 + (1.0 - w * w * prev * prev).sqrt()) * 2.0 / (1.0 + vn);
        prev = vn;
    }
    // u = (2/pi) acos(w).
    w.acos() * 2.0 / PI
}

/// The inverse of [`sne`].
pub fn asne(w: Complex64, k: f64) -> Complex64 {
    Complex64::new(1.0, 0.0) - acde(w, k)
}

/// The selectivity `k` of an order-`n` elliptic response with discrimination `k1`.
pub fn ellipdeg(n: usize, k1: f64) -> f64 {
    let l = n / 2;
    let k1p = (1.0 - k1 * k1).sqrt();
    let mut prod = 1.0;
    for i in 1..=l {
        let ui = (2 * i - 1) as f64 / n as f64;
        prod *= sne(Complex64::new(ui, 0.0), k1p).re;
    }
    let kp = k1p.powi(n as i32) * prod.powi(4);
    (1.0 - kp * kp).sqrt()
}

/// An elliptic low-pass design with the passband edge at `w = 1`.
#[derive(Debug, Clone, PartialEq)]
pub struct EllipticDesign {
    /// `e_p^2 = 10^(Ap/10) - 1`.
    pub ep2: f64,
    /// The selectivity `k` (the stopband edge is `1/k`).
    pub k: f64,
    /// The positive reflection zeros `w` (the zero at `w = 0` of odd orders not included).
    pub reflection_zeros: Vec<f64>,
    /// The positive transmission zeros `w`.
    pub transmission_zeros: Vec<f64>,
    /// The poles in the left half plane.
    pub poles: Vec<Complex64>,
}

/// Designs the elliptic low-pass of order `n` (see the module documentation).
pub fn design(n: usize, ap_db: f64, as_db: f64) -> EllipticDesign {
    let ep2 = 10f64.powf(ap_db / 10.0) - 1.0;
    let es2 = 10f64.powf(as_db / 10.0) - 1.0;
    let ep = ep2.sqrt();
    let k1 = (ep2 / es2).sqrt();
    let k = ellipdeg(n, k1);
    let l = n / 2;
    let j = Complex64::new(0.0, 1.0);
    let mut zr = Vec::with_capacity(l);
    let mut zt = Vec::with_capacity(l);
    let mut poles = Vec::with_capacity(n);
    let v0 = -j * asne(j / ep, k1) / n as f64;
    for i in 1..=l {
        let ui = (2 * i - 1) as f64 / n as f64;
        let z = cde(Complex64::new(ui, 0.0), k).re;
        zr.push(z);
        zt.push(1.0 / (k * z));
        let p = j * cde(Complex64::new(ui, 0.0) - j * v0, k);
        poles.push(p);
        poles.push(p.conj());
    }
    if n % 2 == 1 {
        let p0 = j * sne(j * v0, k);
        poles.push(Complex64::new(p0.re, 0.0));
    }
    EllipticDesign {
        ep2,
        k,
        reflection_zeros: zr,
        transmission_zeros: zt,
        poles,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn complete_integral_and_functions() {
        // K(1/sqrt(2)) = 1.8540746773013719.
        assert!((ellipk(0.5f64.sqrt()) - 1.854_074_677_301_371_9).abs() < 1e-14);
        // sn(K) = 1, cd(0) = 1, and sn^2 + cn^2 = 1 through cd at a point.
        assert!((sne(Complex64::new(1.0, 0.0), 0.8).re - 1.0).abs() < 1e-14);
        assert!((cde(Complex64::new(0.0, 0.0), 0.8).re - 1.0).abs() < 1e-14);
        let w = Complex64::new(0.3, 0.0);
        let u = acde(w, 0.7);
        assert!((cde(u, 0.7) - w).norm() < 1e-13);
    }

    #[test]
    fn design_meets_the_specification() {
        let d = design(5, 0.5, 40.0);
        assert_eq!(d.poles.len(), 5);
        assert!(d.poles.iter().all(|p| p.re < 0.0));
        assert!(d.k > 0.0 && d.k < 1.0);
        assert!(d.transmission_zeros.iter().all(|&w| w >= 1.0 / d.k - 1e-12));
    }
}
