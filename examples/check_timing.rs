//! The phases of `cauer check` timed on a large model in one process: parse, the checks of
//! declarations and steps, and the whole `model::check` (which also elaborates).
//!
//! ```sh
//! cargo run --release --example check_timing -- examples/submarine_actuator.bg
//! ```

use std::time::Instant;

fn main() {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "examples/submarine_actuator.bg".into());
    let source = std::fs::read_to_string(&path).expect("a readable model file");
    let runs = 20;
    let time = |label: &str, f: &dyn Fn()| {
        let start = Instant::now();
        for _ in 0..runs {
            f();
        }
        println!(
            "{label}: {:.2} ms",
            start.elapsed().as_secs_f64() * 1e3 / runs as f64
        );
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
