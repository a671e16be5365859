//! The phases of `cauer check` timed on a model in one process: parse, the checks of
//! declarations and steps, and the whole `model::check` (which also elaborates).
//!
//! ```sh
//! cargo run --release --example check_timing -- examples/submarine_actuator.bg
//! cargo run --release --example check_timing -- --large 2000      # the model of benches/check.rs
//! CHECK_TIMING_RUNS=1 valgrind --tool=callgrind target/release/examples/check_timing --large 2000
//! ```
//!
//! Each phase prints its wall time and its CPU time (on Linux, from `/proc/self/schedstat`, the
//! time the thread ran): on a loaded machine the CPU time is the steadier of the two, and the
//! instruction counts of callgrind are the repeatable measure. `CHECK_TIMING_RUNS` sets the
//! number of runs of each phase (20 by default).

use std::time::Instant;

#[path = "../benches/common/mod.rs"]
mod common;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (path, source) = match args.first().map(String::as_str) {
        Some("--large") => {
            let lines = args.get(1).and_then(|n| n.parse().ok()).unwrap_or(2000);
            ("large.bg".to_string(), common::large_model(lines))
        }
        Some(path) => (
            path.to_string(),
            std::fs::read_to_string(path).expect("a readable model file"),
        ),
        None => {
            let path = "examples/submarine_actuator.bg";
            (
                path.to_string(),
                std::fs::read_to_string(path).expect("a readable model file"),
            )
        }
    };
    println!("{path}: {} lines", source.lines().count());
    let runs: usize = std::env::var("CHECK_TIMING_RUNS")
        .ok()
        .and_then(|n| n.parse().ok())
        .unwrap_or(20);
    let time = |label: &str, f: &dyn Fn()| {
        let start = Instant::now();
        let cpu = cpu_ns();
        for _ in 0..runs {
            f();
        }
        let wall = start.elapsed().as_secs_f64() * 1e3 / runs as f64;
        match (cpu, cpu_ns()) {
            (Some(a), Some(b)) => println!(
                "{label}: {wall:.2} ms wall, {:.2} ms CPU",
                (b - a) as f64 * 1e-6 / runs as f64
            ),
            _ => println!("{label}: {wall:.2} ms wall"),
        }
    };
    time("parse", &|| {
        std::hint::black_box(cauer::lang::parse(&source));
    });
    time("parse + check (declarations and steps)", &|| {
        std::hint::black_box(cauer::model::analyze(&source));
    });
    time("model::check (with elaboration)", &|| {
        std::hint::black_box(cauer::model::check(&path, &source));
    });
}

/// The CPU time this thread has run, in nanoseconds (Linux), or `None`.
fn cpu_ns() -> Option<u64> {
    let stat = std::fs::read_to_string("/proc/self/schedstat").ok()?;
    stat.split_whitespace().next()?.parse().ok()
}
