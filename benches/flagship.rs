//! The whole flagship example as a process: `cauer run examples/submarine_actuator.bg --quiet`
//! (criterion); run with `cargo bench --bench flagship`. The README records the result.

use criterion::{criterion_group, criterion_main, Criterion};
use std::process::{Command, Stdio};

fn flagship(c: &mut Criterion) {
    let exe = env!("CARGO_BIN_EXE_cauer");
    let mut group = c.benchmark_group("flagship");
    group.sample_size(10);
    group.bench_function("cauer_run_submarine_actuator", |b| {
        b.iter(|| {
            let status = Command::new(exe)
                .args(["run", "examples/submarine_actuator.bg", "--quiet"])
                .stdout(Stdio::null())
                .status()
                .expect("cauer runs");
            assert!(status.success());
        })
    });
    group.finish();
}

criterion_group!(benches, flagship);
criterion_main!(benches);
