//! Benchmarks for the simulation layer (criterion); run with `cargo bench --bench simulation`.
//!
//! The figure of merit is simulated seconds per wall-clock second for the emergency surfacing
//! (goal: at least 10^4 times faster than real time): criterion reports the time per run, and the
//! run's simulated duration is printed once so the ratio can be read off.

use cauer::sim::maneuver::{run, EmergencySurfacing, FullSweep, ManeuverConfig, Scenario};
use criterion::{criterion_group, criterion_main, Criterion};
use std::time::Instant;

fn emergency_surfacing(c: &mut Criterion) {
    let config = ManeuverConfig::default();
    let scenario = Scenario::EmergencySurfacing(EmergencySurfacing::default());
    let start = Instant::now();
    let r = run(&scenario, &config, &mut |_| {}).expect("surfacing runs");
    let wall = start.elapsed().as_secs_f64();
    eprintln!(
        "emergency surfacing: {:.1} s simulated in {:.3} ms: {:.0} simulated seconds per second",
        r.duration_s,
        wall * 1e3,
        r.duration_s / wall
    );
    c.bench_function("emergency_surfacing", |b| {
        b.iter(|| std::hint::black_box(run(&scenario, &config, &mut |_| {}).expect("runs")))
    });
    let sweep = Scenario::FullSweep(FullSweep::default());
    c.bench_function("full_sweep", |b| {
        b.iter(|| std::hint::black_box(run(&sweep, &config, &mut |_| {}).expect("runs")))
    });
}

criterion_group!(benches, emergency_surfacing);
criterion_main!(benches);
