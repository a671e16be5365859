//! Benchmarks of the exact positive-real test (criterion); run with `cargo bench --bench passivity`.
//!
//! `pr_ladder_degN`: the full exact test (pole analysis, the Hurwitz tests of `D` and `N + D`:
//! Routh arrays up to degree 16 and Hermite-Biehler interlacing above, `P(x)` with its
//! square-free decomposition and VCA isolation, the Sturm display skipped above degree 16) of the
//! input impedance of a random RLC ladder whose impedance has degree N (N/2 sections, each a
//! series inductor with resistance and a shunt capacitor with conductance, over a load resistor).
//! The goal is under 10 ms at degree 32; sympy's exact Sturm root count takes about 20 s there
//! (measured with sympy, see benches/README.md).

use cauer::number::{rat, Rational};
use cauer::passivity::is_positive_real;
use cauer::poly::RationalFunction;
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

/// A small deterministic generator (SplitMix64) so that the benches need no rand crate.
fn splitmix(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A value in 1..=9.
fn digit(state: &mut u64) -> Rational {
    rat((splitmix(state) % 9 + 1) as i64)
}

/// The input impedance of a random RLC ladder of the given degree (even).
pub fn ladder(degree: usize, seed: u64) -> RationalFunction<Rational> {
    let mut st = seed;
    let s = RationalFunction::<Rational>::s();
    let mut z = RationalFunction::constant(digit(&mut st));
    for _ in 0..degree / 2 {
        // Shunt C s + G, then series L s + R.
        let y = &(&RationalFunction::constant(digit(&mut st)) * &s)
            + &RationalFunction::constant(digit(&mut st) / rat(10));
        let y_total = &y + &z.inv().expect("nonzero");
        z = y_total.inv().expect("nonzero");
        let series = &(&RationalFunction::constant(digit(&mut st)) * &s)
            + &RationalFunction::constant(digit(&mut st) / rat(10));
        z = &z + &series;
    }
    z
}

fn bench(c: &mut Criterion) {
    for degree in [16usize, 32, 64] {
        let z = ladder(degree, 7 + degree as u64);
        assert_eq!(z.num().degree(), Some(degree));
        assert!(is_positive_real(&z).positive_real);
        c.bench_function(&format!("pr_ladder_deg{degree}"), |b| {
            b.iter(|| black_box(is_positive_real(black_box(&z))))
        });
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10).measurement_time(std::time::Duration::from_secs(3));
    targets = bench
}
criterion_main!(benches);
