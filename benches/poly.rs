//! Benchmarks of the polynomial layer (criterion); run with `cargo bench --bench poly`.
//!
//! - `freq_response_deg8_1e6`: a degree-8/degree-8 rational function at 10^6 points of the jw
//!   axis (goal: at most 10 ns a point; numpy's polyval takes about 53 ns a point here).
//! - `exact_gcd_deg20`: exact GCD of two degree-20 rational polynomials sharing a degree-6 factor.
//! - `roots_deg50`: all roots of a degree-50 polynomial.

use cauer::number::{rat, Rational};
use cauer::poly::{logspace, roots, FrequencyResponse, Poly, RationalFunction};
use criterion::{criterion_group, criterion_main, Criterion};
use num_complex::Complex64;
use std::hint::black_box;

/// A small deterministic generator (SplitMix64) so that the benches need no rand crate.
fn splitmix(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

fn random_poly(state: &mut u64, degree: usize) -> Poly<Rational> {
    Poly::from_ascending(
        (0..=degree)
            .map(|_| rat((splitmix(state) % 19) as i64 - 9).max(rat(1)))
            .collect(),
    )
}

fn bench(c: &mut Criterion) {
    let f = RationalFunction::new(
        Poly::from_descending(vec![1.0, 2.0, 3.0, 4.0, 5.0, 4.0, 3.0, 2.0, 1.0]),
        Poly::from_descending(vec![1.0, 1.5, 2.5, 3.5, 4.5, 3.5, 2.5, 1.5, 0.5]),
    )
    .unwrap();
    let fr = FrequencyResponse::new(&f);
    let ws = logspace(1e-3, 1e3, 1_000_000);
    let mut out = vec![Complex64::new(0.0, 0.0); ws.len()];
    let mut group = c.benchmark_group("poly");
    group.sample_size(10);
    group.bench_function("freq_response_deg8_1e6", |b| {
        b.iter(|| fr.eval_into(black_box(&ws), &mut out))
    });
    let mut state = 7u64;
    let common = random_poly(&mut state, 6);
    let a = &random_poly(&mut state, 14) * &common;
    let b2 = &random_poly(&mut state, 14) * &common;
    group.bench_function("exact_gcd_deg20", |b| b.iter(|| black_box(&a).gcd(&b2)));
    let p50 = Poly::from_ascending(
        (0..=50)
            .map(|_| (splitmix(&mut state) % 1000) as f64 / 100.0 + 0.5)
            .collect(),
    );
    group.bench_function("roots_deg50", |b| b.iter(|| roots(black_box(&p50))));
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
