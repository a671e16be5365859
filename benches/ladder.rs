//! Two-port ladder benchmarks (criterion); run with `cargo bench --bench ladder`.
//!
//! - `elliptic_order_11`: the elliptic low-pass of order 11 (0.5 dB ripple, 40 dB stopband)
//!   designed, realized as a ladder between equal terminations and verified (release criterion:
//!   under 20 ms).
//! - `butterworth_order_20`: the Butterworth ladder of order 20 between 1 and 2 ohm.

use cauer::number::rat;
use cauer::realization::darlington::prototype::{
    prototype, realize_prototype, Family, PrototypeSpec,
};
use cauer::realization::darlington::TwoPortOptions;
use criterion::{criterion_group, criterion_main, Criterion};

fn ladder(family: Family, order: usize, load: i64) {
    let spec = PrototypeSpec {
        family,
        order,
        ripple_db: 0.5,
        stop_db: 40.0,
    };
    let p = prototype(&spec).expect("a valid prototype");
    let r =
        realize_prototype(&p, &rat(1), &rat(load), &TwoPortOptions::default()).expect("a ladder");
    assert!(r.verification.input_impedance_positive_real);
}

fn benches(c: &mut Criterion) {
    let mut g = c.benchmark_group("ladder");
    g.sample_size(10);
    g.bench_function("elliptic_order_11", |b| {
        b.iter(|| ladder(Family::Elliptic, 11, 1))
    });
    g.bench_function("butterworth_order_20", |b| {
        b.iter(|| ladder(Family::Butterworth, 20, 2))
    });
    g.finish();
}

criterion_group!(group, benches);
criterion_main!(group);
