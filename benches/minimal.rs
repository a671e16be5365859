//! The minimal search (criterion); run with `cargo bench --bench minimal`.
//!
//! - `minimal_biquadratic_6`: the flagship's `Zred` (`benches/data/flagship_zred.txt`) over every
//!   network of up to six elements (`all_sizes`: no stop at the first size that succeeds), the
//!   issue's goal is under 1 s;
//! - `minimal_bicubic_5`: the bicubic impedance of `R1 + (C1 || (L1 + (R2 || C2)))` with
//!   `R1 = 1, C1 = 1/2, L1 = 2, R2 = 3, C2 = 1/3` over every network of up to five elements
//!   (goal under 5 s).
//!
//! The catalogue of topologies is built once per process before the measurement.

use cauer::number::{rat, ratio, rational_from_f64, Rational};
use cauer::poly::{Poly, RationalFunction};
use cauer::realization::minimal::{catalogue, minimal, MinimalOptions, Topology};
use cauer::realization::ElementKind::{Capacitance, Inductance, Resistance};
use criterion::{criterion_group, criterion_main, Criterion};

fn zred() -> RationalFunction<Rational> {
    let text = include_str!("data/flagship_zred.txt");
    let mut lines = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty());
    let mut poly = || {
        Poly::from_descending(
            lines
                .next()
                .expect("two lines")
                .split_whitespace()
                .map(|x| rational_from_f64(x.parse().expect("a number")).expect("finite"))
                .collect(),
        )
    };
    let n = poly();
    let d = poly();
    RationalFunction::new(n, d).expect("a function")
}

fn bicubic() -> RationalFunction<Rational> {
    let t = Topology::Series(vec![
        Topology::Leaf(Resistance),
        Topology::Parallel(vec![
            Topology::Leaf(Capacitance),
            Topology::Series(vec![
                Topology::Leaf(Inductance),
                Topology::Parallel(vec![
                    Topology::Leaf(Resistance),
                    Topology::Leaf(Capacitance),
                ]),
            ]),
        ]),
    ]);
    let (n, d) = t.pair(&[rat(1), ratio(1, 2), rat(2), rat(3), ratio(1, 3)]);
    RationalFunction::new(n, d).expect("a function")
}

fn bench(c: &mut Criterion) {
    let _ = catalogue::catalogue();
    let mut g = c.benchmark_group("minimal");
    g.sample_size(10);
    let z = zred();
    let all6 = MinimalOptions {
        max_elements: 6,
        all_sizes: true,
        ..MinimalOptions::default()
    };
    g.bench_function("minimal_biquadratic_6", |b| {
        b.iter(|| minimal(&z, &all6).expect("Zred has five-element realizations"))
    });
    let z3 = bicubic();
    let all5 = MinimalOptions {
        max_elements: 5,
        all_sizes: true,
        ..MinimalOptions::default()
    };
    g.bench_function("minimal_bicubic_5", |b| {
        b.iter(|| minimal(&z3, &all5).expect("the bicubic has a five-element realization"))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
