//! A measured-like mechanical impedance, fitted, certified and realized as a spring-damper-inerter
//! network, with the recovered element values next to the true ones.
//!
//! The "measurement" is the impedance `Z = F / v` of a strut made of a damper `c1`, an inerter
//! `b` and a Maxwell branch (a spring `k` in series with a damper `c2`), all in parallel:
//!
//! `Z(s) = c1 + b s + k c2 / (c2 s + k)`,
//!
//! sampled at 100 frequencies from 0.5 to 500 rad/s with 1 % complex noise (a fixed
//! pseudo-random sequence, so the files are reproducible). `cargo run --example fit_strut write`
//! rewrites `examples/fit_strut/strut.csv` and `strut.z1p`; without `write` the example only
//! reads the text it generates, fits both forms, and prints the comparison.

use cauer::domain::{Domain, Frame};
use cauer::fit::{self, FitOptions, OrderChoice};
use cauer::realization::Method;
use num_complex::Complex64;

const C1: f64 = 50.0;
const B: f64 = 2.0;
const K: f64 = 400.0;
const C2: f64 = 30.0;

fn truth(s: Complex64) -> Complex64 {
    C1 + B * s + K * C2 / (C2 * s + K)
}

/// A small deterministic generator of standard normal numbers (xorshift and Box-Muller).
struct Noise(u64);

impl Noise {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn normal(&mut self) -> f64 {
        let u1 = self.uniform().max(1e-300);
        let u2 = self.uniform();
        (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
    }
}

fn samples() -> (Vec<f64>, Vec<Complex64>) {
    let omega = cauer::poly::logspace(0.5, 500.0, 100);
    let mut noise = Noise(0x9e37_79b9_7f4a_7c15);
    let values = omega
        .iter()
        .map(|w| {
            let z = truth(Complex64::new(0.0, *w));
            // 1 % relative noise: each of the real and imaginary parts of the factor has a
            // standard deviation of 0.01 / sqrt 2.
            let eps = Complex64::new(noise.normal(), noise.normal()) * (0.01 / 2f64.sqrt());
            z * (1.0 + eps)
        })
        .collect();
    (omega, values)
}

fn csv(omega: &[f64], values: &[Complex64]) -> String {
    let mut out = String::from(
        "# Impedance F/v of a strut (N s/m): c1 = 50, b = 2, k = 400, c2 = 30, 1 % noise\nw,re,im\n",
    );
    for (w, z) in omega.iter().zip(values) {
        out.push_str(&format!("{w:?},{:?},{:?}\n", z.re, z.im));
    }
    out
}

fn z1p(omega: &[f64], values: &[Complex64]) -> String {
    let mut out = String::from(
        "! Impedance F/v of a strut (N s/m): c1 = 50, b = 2, k = 400, c2 = 30, 1 % noise\n\
         ! Touchstone 1.1; R 1 so that the normalized values are the impedance itself.\n\
         # Hz Z MA R 1\n",
    );
    for (w, z) in omega.iter().zip(values) {
        let f = w / (2.0 * std::f64::consts::PI);
        out.push_str(&format!(
            "{f:?} {:?} {:?}\n",
            z.norm(),
            z.arg().to_degrees()
        ));
    }
    out
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let (omega, values) = samples();
    let csv_text = csv(&omega, &values);
    let z1p_text = z1p(&omega, &values);
    if std::env::args().nth(1).as_deref() == Some("write") {
        std::fs::write("examples/fit_strut/strut.csv", &csv_text)?;
        std::fs::write("examples/fit_strut/strut.z1p", &z1p_text)?;
        println!("wrote examples/fit_strut/strut.csv and strut.z1p");
    }
    let options = FitOptions {
        order: OrderChoice::Tolerance {
            tol: 0.02,
            max_order: 6,
        },
        enforce_passivity: true,
        ..FitOptions::default()
    };
    for (name, text) in [("strut.csv", &csv_text), ("strut.z1p", &z1p_text)] {
        let f = fit::fit_contents(name, text, &options)?;
        println!("== {name}");
        println!(
            "order {}, relative error rms {:.4} max {:.4}, poles {:?}",
            f.model.order(),
            f.rms_error,
            f.max_error,
            f.model.poles
        );
        println!(
            "passivity: {} ({} test){}",
            if f.passivity.positive_real {
                "positive real"
            } else {
                "NOT positive real"
            },
            f.passivity.test,
            match &f.enforcement {
                Some(e) => format!(", enforced: added rms error {:.2e}", e.added_error),
                None => String::new(),
            }
        );
        let r = fit::realize_fit(
            &f,
            Method::Auto,
            &Domain::Translational {
                frame: Frame::Floating,
            },
        )?;
        println!(
            "realized by {} ({} parts); network against the data: rms {:.4} max {:.4}",
            r.realization.method,
            r.realization.network.element_count(),
            r.data_rms_error,
            r.data_max_error
        );
        let doc = cauer::emit::Document {
            name: "strut",
            function: &r.function,
            realization: &r.realization,
            circuit: &r.circuit,
        };
        let json = cauer::emit::json::emit(&doc);
        println!(
            "{:<10} {:<10} {:>12} {:>12} {:>8}",
            "element", "kind", "recovered", "true", "error"
        );
        for e in json["elements"].as_array().into_iter().flatten() {
            let kind = e["kind"].as_str().unwrap_or("?");
            let value = e["value"].as_f64().unwrap_or(f64::NAN);
            // The true value of the same kind nearest to the recovered one.
            let candidates: &[f64] = match kind {
                "damper" => &[C1, C2],
                "spring" => &[K],
                "inerter" | "mass" => &[B],
                _ => &[],
            };
            let t = candidates
                .iter()
                .copied()
                .min_by(|a, b| {
                    ((a - value).abs())
                        .partial_cmp(&(b - value).abs())
                        .unwrap_or(std::cmp::Ordering::Equal)
                })
                .unwrap_or(f64::NAN);
            println!(
                "{:<10} {:<10} {:>12.5} {:>12.5} {:>7.2}%",
                e["name"].as_str().unwrap_or("?"),
                kind,
                value,
                t,
                100.0 * (value - t).abs() / t
            );
        }
    }
    Ok(())
}
