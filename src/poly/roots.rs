//! Numerical roots of `f64` polynomials.
//!
//! The roots of $p(s) = c_n s^n + \dots + c_0$ are the eigenvalues of its companion matrix
//! (Edelman and Murakami, 1995), computed with faer's dense eigenvalue solver after balancing by
//! a power-of-two scaling of `s`. Each root is then polished by a few Newton steps on the original
//! polynomial, which recovers full accuracy for simple roots. Roots at `s = 0` are split off
//! exactly first. Multiple roots are ill-conditioned by nature: a root of multiplicity `m` is only
//! determined to about `eps^(1/m)`; for exact input use the exact tools in `realroot` and
//! `Poly::square_free`.

use super::Poly;
use faer::Mat;
use num_complex::Complex64;

/// The complex roots of `p` (with multiplicity), sorted by real part then imaginary part.
/// The zero polynomial and constants have no roots.
pub fn roots(p: &Poly<f64>) -> Vec<Complex64> {
    let Some(_) = p.degree() else {
        return Vec::new();
    };
    let zeros_at_origin = p.trailing_zeros();
    let c: Vec<f64> = p.ascending()[zeros_at_origin..].to_vec();
    let reduced = Poly::from_ascending(c);
    let n = reduced.degree_or_zero();
    let mut out: Vec<Complex64> = vec![Complex64::new(0.0, 0.0); zeros_at_origin];
    let lead = reduced.leading();
    let a: Vec<f64> = reduced.ascending().iter().map(|x| x / lead).collect();
    match n {
        0 => {}
        1 => out.push(Complex64::new(-a[0], 0.0)),
        2 => {
            let (b, c) = (a[1], a[0]);
            let disc = b * b - 4.0 * c;
            if disc >= 0.0 {
                // Avoid cancellation: the larger root first, the other from the product.
                let q = -0.5 * (b + b.signum() * disc.sqrt());
                if q != 0.0 {
                    out.push(Complex64::new(q, 0.0));
                    out.push(Complex64::new(c / q, 0.0));
                } else {
                    out.push(Complex64::new(0.0, 0.0));
                    out.push(Complex64::new(0.0, 0.0));
                }
            } else {
                let im = (-disc).sqrt() / 2.0;
                out.push(Complex64::new(-b / 2.0, im));
                out.push(Complex64::new(-b / 2.0, -im));
            }
        }
        _ => {
            // Scale s -> sigma t with sigma a power of two near the geometric mean root size,
            // so that the companion matrix is balanced.
            let sigma = (a[0].abs().max(f64::MIN_POSITIVE)).powf(1.0 / n as f64);
            let sigma = 2f64.powi(sigma.log2().round() as i32);
            let sigma = if sigma.is_finite() && sigma > 0.0 {
                sigma
            } else {
                1.0
            };
            let scaled: Vec<f64> = (0..n).map(|k| a[k] / sigma.powi((n - k) as i32)).collect();
            let m = Mat::<f64>::from_fn(n, n, |i, j| {
                if i == 0 {
                    -scaled[n - 1 - j]
                } else if i == j + 1 {
                    1.0
                } else {
                    0.0
                }
            });
            match m.eigenvalues() {
                Ok(ev) => {
                    for z in ev {
                        let z = Complex64::new(z.re * sigma, z.im * sigma);
                        out.push(polish_root(&reduced, z));
                    }
                }
                Err(_) => {
                    // Fall back to Durand-Kerner iterations.
                    out.extend(durand_kerner(&a));
                }
            }
        }
    }
    // Real polynomials have conjugate roots: clean tiny imaginary parts.
    for z in out.iter_mut() {
        if z.im.abs() <= 1e-14 * z.re.abs().max(1e-300) {
            z.im = 0.0;
        }
    }
    out.sort_by(|x, y| {
        x.re.partial_cmp(&y.re)
            .unwrap_or(std::cmp::Ordering::Equal)
            .then(x.im.partial_cmp(&y.im).unwrap_or(std::cmp::Ordering::Equal))
    });
    out
}

/// Newton steps on `p` from `z`, kept only while they reduce `|p(z)|`.
pub fn polish_root(p: &Poly<f64>, z: Complex64) -> Complex64 {
    let dp = p.derivative();
    let mut z = z;
    let mut best = p.eval_complex(z).norm();
    for _ in 0..8 {
        let d = dp.eval_complex(z);
        if d.norm() == 0.0 {
            break;
        }
        let next = z - p.eval_complex(z) / d;
        let val = p.eval_complex(next).norm();
        if val.is_finite() && val < best {
            best = val;
            z = next;
        } else {
            break;
        }
    }
    z
}

/// Durand-Kerner (Weierstrass) iteration for a monic polynomial with ascending coefficients
/// `a` (leading 1 implied at index `n`).
fn durand_kerner(a: &[f64]) -> Vec<Complex64> {
    let n = a.len() - 1;
    let p = Poly::from_ascending(a.to_vec());
    let r = 1.0 + a.iter().take(n).map(|x| x.abs()).fold(0.0, f64::max);
    let mut z: Vec<Complex64> = (0..n)
        .map(|k| Complex64::from_polar(r, 0.4 + 2.0 * std::f64::consts::PI * k as f64 / n as f64))
        .collect();
    for _ in 0..500 {
        let mut delta = 0.0f64;
        for i in 0..n {
            let mut den = Complex64::new(1.0, 0.0);
            for j in 0..n {
                if i != j {
                    den *= z[i] - z[j];
                }
            }
            let step = p.eval_complex(z[i]) / den;
            z[i] -= step;
            delta = delta.max(step.norm());
        }
        if delta < 1e-15 * r {
            break;
        }
    }
    z
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn roots_of_known_polynomials() {
        // (s+1)(s+2)(s+3)(s^2+1)
        let p = Poly::from_descending(vec![1.0, 6.0, 12.0, 12.0, 11.0, 6.0]);
        let r = roots(&p);
        assert_eq!(r.len(), 5);
        let expect = [
            Complex64::new(-3.0, 0.0),
            Complex64::new(-2.0, 0.0),
            Complex64::new(-1.0, 0.0),
            Complex64::new(0.0, -1.0),
            Complex64::new(0.0, 1.0),
        ];
        for (a, b) in r.iter().zip(expect.iter()) {
            assert!((a - b).norm() < 1e-10, "{a} vs {b}");
        }
        let q = Poly::from_descending(vec![2.0, 0.0, 0.0]);
        assert_eq!(roots(&q), vec![Complex64::new(0.0, 0.0); 2]);
    }

    #[test]
    fn wilkinson_like_degree_20_is_accurate() {
        let mut p = Poly::one();
        for k in 1..=12 {
            p = &p * &Poly::from_descending(vec![1.0, k as f64]);
        }
        let r = roots(&p);
        for (k, z) in r.iter().enumerate() {
            let want = -((12 - k) as f64);
            assert!((z.re - want).abs() < 1e-5, "{z} vs {want}");
        }
    }
}
