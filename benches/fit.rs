//! Criterion benchmarks of vector fitting: the flagship's Za(jw) (200 points, four real starting
//! poles) and a six-pole one-port, the fit alone and the whole pipeline with the exact passivity
//! certificate. The side-by-side comparison with scikit-rf is `benches/fit_vs_skrf.py`.

use cauer::fit::{self, vf, Asymptote, FitOptions, OrderChoice, StartingPoles, Weighting};
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use num_complex::Complex64;

fn za() -> (Vec<f64>, Vec<Vec<Complex64>>) {
    let num = [
        170133.33333333334,
        2213102.222222222,
        6146152.555816955,
        2942625.7564094616,
        323565.1667973666,
    ];
    let den = [
        1.0,
        2.8666666666666667,
        3.0544444444444445,
        1.4333333333333333,
        0.25,
    ];
    let eval = |c: &[f64], s: Complex64| c.iter().fold(Complex64::new(0.0, 0.0), |a, x| a * s + x);
    let omega = cauer::poly::logspace(1e-2, 1e2, 200);
    let h = omega
        .iter()
        .map(|w| {
            let s = Complex64::new(0.0, *w);
            vec![eval(&num, s) / eval(&den, s)]
        })
        .collect();
    (omega, h)
}

fn bench(c: &mut Criterion) {
    let (omega, h) = za();
    c.bench_function("vector_fit za 200 points 4 real poles", |b| {
        b.iter(|| {
            vf::vector_fit(
                black_box(&omega),
                black_box(&h),
                1,
                4,
                &StartingPoles::Real,
                &Weighting::Uniform,
                Asymptote::Proper,
                50,
                1e-10,
            )
            .unwrap()
        })
    });
    let data =
        fit::FrequencyData::one_port(omega.clone(), h.iter().map(|r| r[0]).collect()).unwrap();
    let options = FitOptions {
        order: OrderChoice::Fixed(4),
        start: StartingPoles::Real,
        ..FitOptions::default()
    };
    c.bench_function("fit za with exact passivity certificate", |b| {
        b.iter(|| fit::fit(black_box(&data), &options).unwrap())
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
