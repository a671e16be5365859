//! Realization benchmarks (criterion); run with `cargo bench --bench realization`.
//!
//! - `bott_duffin_degree_6` and `bott_duffin_degree_8`: Bott-Duffin on minimum functions built by
//!   Gewertz's construction ([`cauer::realization::gewertz`]) with denominators
//!   `(s^2+s+1)(s^2+2s+5)(s^2+s/2+9)` and that times `(s^2+3s+20)`, and real parts
//!   `(u-2)^2 (u+1)(u+3)` and `(u-2)^2 (u+1)(u+3)(u+5)` (a minimum at `w^2 = 2`).
//! - `brune_degree_6`: Brune on the degree-6 function.
//! - `auto_flagship_zred`: `auto` (transformerless, as `realize Zred domain electrical kt = 100`
//!   runs it) on the flagship's reduced function `Zred`, whose `f64` coefficients are stored in
//!   `benches/data/flagship_zred.txt` (numerator, then denominator, descending, one line each).

use cauer::number::{rat, ratio, Rational};
use cauer::poly::{Poly, RationalFunction};
use cauer::realization::{auto, gewertz::gewertz, realize, Method};
use criterion::{criterion_group, criterion_main, Criterion};

type P = Poly<Rational>;

fn quad(b: Rational, c: Rational) -> P {
    P::from_descending(vec![rat(1), b, c])
}

fn lin(c: i64) -> P {
    P::from_descending(vec![rat(1), rat(c)])
}

/// The degree-6 (`extra = false`) or degree-8 minimum function of the module documentation.
pub fn minimum_function(extra: bool) -> RationalFunction<Rational> {
    let mut d = quad(rat(1), rat(1)) * quad(rat(2), rat(5)) * quad(ratio(1, 2), rat(9));
    let mut a = quad(rat(-4), rat(4)) * lin(1) * lin(3);
    if extra {
        d = d * quad(rat(3), rat(20));
        a = a * lin(5);
    }
    gewertz(&d, &a).expect("a Hurwitz denominator")
}

fn zred() -> RationalFunction<Rational> {
    let text = include_str!("data/flagship_zred.txt");
    let mut lines = text
        .lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'));
    let mut row = || -> Poly<f64> {
        Poly::from_descending(
            lines
                .next()
                .expect("two lines")
                .split_whitespace()
                .map(|x| x.parse::<f64>().expect("a float"))
                .collect(),
        )
    };
    let (n, d) = (row(), row());
    let f = RationalFunction::new(n, d).expect("a nonzero denominator");
    RationalFunction::from_f64_exact(&f).expect("finite coefficients")
}

fn benches(c: &mut Criterion) {
    let mut g = c.benchmark_group("realization");
    g.sample_size(10);
    let z6 = minimum_function(false);
    let z8 = minimum_function(true);
    g.bench_function("bott_duffin_degree_6", |b| {
        b.iter(|| realize(&z6, Method::BottDuffin).expect("realizable"))
    });
    g.bench_function("bott_duffin_degree_8", |b| {
        b.iter(|| realize(&z8, Method::BottDuffin).expect("realizable"))
    });
    g.bench_function("brune_degree_6", |b| {
        b.iter(|| realize(&z6, Method::Brune).expect("realizable"))
    });
    let zr = zred();
    g.bench_function("auto_flagship_zred", |b| {
        b.iter(|| auto::auto(&zr, auto::Preference::Transformerless).expect("realizable"))
    });
    g.finish();
}

criterion_group!(realization, benches);
criterion_main!(realization);
