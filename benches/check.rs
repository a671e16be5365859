//! The checker on a large model (criterion); run with `cargo bench --bench check`.
//!
//! `check_2000_lines`: `cauer::model::check` (parse, check of declarations and steps,
//! elaboration) of a 2,000-line model made like the examples: parameters with units, a bond
//! graph of masses, springs and dampers on a row of junctions, a chain of sections, and steps
//! over parameter functions. The goal is under 20 ms in a release build, so that an editor can
//! re-check on every keystroke.

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

mod common;

use common::large_model;

fn bench(c: &mut Criterion) {
    let source = large_model(2000);
    let report = cauer::model::check("large.bg", &source);
    assert_eq!(report.errors, 0, "{:#?}", report.diagnostics.first());
    let lines = source.lines().count();
    c.bench_function(&format!("check_{lines}_lines"), |b| {
        b.iter(|| cauer::model::check("large.bg", black_box(&source)))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
