//! Benchmarks of the reduction layer (criterion); run with `cargo bench --bench reduction`.
//!
//! Random stable SISO systems of order 4, 50, 200 and 800 (fixed seed, generated here: a
//! random dense `A` shifted left of its spectral abscissa, random `B`, `C`, `D`).
//! - `hsv/n`: the Hankel singular values (Schur form, two Hammarling solves, an SVD).
//! - `truncate/n`: square-root balanced truncation to order 10 (2 for `n = 4`).
//!
//! Goals, against python-control with slycot (AB09AD) on this machine: n = 4 under about
//! 1.4 us per call (50 times faster than python-control's 70 us), n = 800 under 1.7 s.

use cauer::reduction::{
    balanced_truncation, hankel_singular_values, OrderChoice, StateSpace, TruncationMethod,
};
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use faer::Mat;
use std::hint::black_box;
use std::time::Duration;

/// A small deterministic generator (SplitMix64) so that the benches need no rand crate.
fn splitmix(state: &mut u64) -> f64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^= z >> 31;
    (z >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
}

fn random_stable(n: usize, seed: u64) -> StateSpace {
    let mut st = seed;
    let a = Mat::from_fn(n, n, |_, _| splitmix(&mut st) / (n as f64).sqrt());
    let max_re = a
        .eigenvalues()
        .unwrap()
        .iter()
        .map(|z| z.re)
        .fold(f64::NEG_INFINITY, f64::max);
    let shift = max_re + 0.1;
    StateSpace {
        A: Mat::from_fn(n, n, |i, j| a[(i, j)] - if i == j { shift } else { 0.0 }),
        B: Mat::from_fn(n, 1, |_, _| splitmix(&mut st)),
        C: Mat::from_fn(1, n, |_, _| splitmix(&mut st)),
        D: Mat::from_fn(1, 1, |_, _| splitmix(&mut st)),
    }
}

fn bench(c: &mut Criterion) {
    for n in [4usize, 50, 200, 800] {
        let sys = random_stable(n, 2026 + n as u64);
        // The random systems' Hankel singular values decay fast (the minimal order is about 21
        // at n = 50), so the reduced order is fixed at 2 for n = 4 and 10 otherwise.
        let r = if n == 4 { 2 } else { 10 };
        let mut group = c.benchmark_group("reduction");
        if n >= 200 {
            group.sample_size(10);
            group.measurement_time(Duration::from_secs(if n >= 800 { 20 } else { 5 }));
        }
        group.bench_with_input(BenchmarkId::new("hsv", n), &sys, |b, sys| {
            b.iter(|| hankel_singular_values(black_box(sys)).unwrap())
        });
        group.bench_with_input(BenchmarkId::new("truncate", n), &sys, |b, sys| {
            b.iter(|| {
                balanced_truncation(
                    black_box(sys),
                    OrderChoice::Fixed(r),
                    TruncationMethod::Balanced,
                )
                .unwrap()
            })
        });
        group.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
