//! The checker on a large model (criterion); run with `cargo bench --bench check`.
//!
//! `check_2000_lines`: `cauer::model::check` (parse, check of declarations and steps,
//! elaboration) of a 2,000-line model made like the examples: parameters with units, a bond
//! graph of masses, springs and dampers on a row of junctions, a chain of sections, and steps
//! over parameter functions. The goal is under 20 ms in a release build, so that an editor can
//! re-check on every keystroke.

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;

/// A model of about `lines` lines.
pub fn large_model(lines: usize) -> String {
    let n = lines / 5;
    let mut out = String::from("cauer 1\nmodel large \"a large model made like the examples\"\n");
    for k in 0..n {
        out.push_str(&format!("param m{k} = {} kg      # mass {k}\n", k + 1));
        out.push_str(&format!("param c{k} = {} N*s/m   # damper {k}\n", k + 2));
    }
    out.push_str("bondgraph g domain translational {\n  Sf v0\n");
    for k in 0..n / 2 {
        out.push_str(&format!("  1 j{k} ; I i{k} = m{k} ; R r{k} = c{k}\n"));
    }
    out.push_str("  bond v0 -> j0\n");
    for k in 0..n / 2 {
        out.push_str(&format!("  bond j{k} -> i{k} ; bond j{k} -> r{k}\n"));
        if k + 1 < n / 2 {
            out.push_str(&format!("  bond j{k} -> j{}\n", k + 1));
        }
    }
    out.push_str("}\nchain line domain translational {\n");
    for k in 0..n / 2 {
        out.push_str(&format!(
            "  series c{k} + m{k}*s\n  shunt 1/(c{k} + m{k}*s)\n"
        ));
    }
    out.push_str("}\n");
    for k in 0..n / 4 {
        out.push_str(&format!(
            "param Z{k} = c{k} + m{k}*s\ncheck passivity Z{k}\n"
        ));
    }
    out
}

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
