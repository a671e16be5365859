//! `cauer lsp` driven over its stdio on the 2,000-line model of `benches/check.rs` (criterion);
//! run with `cargo bench --bench lsp` (the release binary).
//!
//! - `lsp_diagnostics_after_change`: from writing a `didChange` (the whole text, alternately with
//!   and without a typo) to reading its `publishDiagnostics`. Goal: under 30 ms.
//! - `lsp_completion`: from writing a `completion` request in the step section to reading its
//!   response. Goal: under 10 ms.
//! - `lsp_hover`: the same for a hover on a parameter (after the first, whose elaboration makes
//!   the parameter values, every hover of an unchanged text is answered from them).
//! - `lsp_memory_after_edits` (printed, not timed): the server's resident memory (`VmRSS`) after
//!   10,000 edits of the flagship (`examples/submarine_actuator.bg`), each checked and published
//!   before the next. Goal: under 50 MB. `LSP_MEMORY_EDITS` sets the number of edits.

use criterion::{criterion_group, criterion_main, Criterion};
use serde_json::json;

mod common;
#[path = "../tests/lsp_client/mod.rs"]
mod lsp_client;

use common::large_model;
use lsp_client::Client;

const URI: &str = "file:///tmp/large.bg";

/// The server's memory after many edits of the flagship (see the module documentation).
fn memory_after_edits() {
    let edits: i64 = std::env::var("LSP_MEMORY_EDITS")
        .ok()
        .and_then(|n| n.parse().ok())
        .unwrap_or(10_000);
    let text = include_str!("../examples/submarine_actuator.bg");
    let uri = "file:///tmp/submarine_actuator.bg";
    let mut client = Client::start(env!("CARGO_BIN_EXE_cauer"));
    client.notify(
        "textDocument/didOpen",
        json!({ "textDocument": { "uri": uri, "languageId": "bg", "version": 0, "text": text } }),
    );
    client.diagnostics();
    let opened = client.rss_kib();
    let start = std::time::Instant::now();
    let mut make = |k: i64| lsp_client::flagship_edit(text, k);
    client.edit_many(uri, 1, edits, &mut make);
    let elapsed = start.elapsed().as_secs_f64();
    let after = client.rss_kib();
    println!(
        "lsp_memory_after_edits: VmRSS {:.1} MB after opening the flagship, {:.1} MB after {edits} \
         edits ({:.2} ms an edit, change to diagnostics)",
        opened as f64 / 1024.0,
        after as f64 / 1024.0,
        elapsed * 1e3 / edits as f64
    );
    assert!(
        after < 50 * 1024,
        "the server holds {after} KiB after {edits} edits"
    );
    assert!(client.shutdown().success());
}

fn bench(c: &mut Criterion) {
    memory_after_edits();
    let source = large_model(2000);
    let typo = source.replacen("= m0 ;", "= m0x ;", 1);
    assert_ne!(source, typo);
    let mut client = Client::start(env!("CARGO_BIN_EXE_cauer"));
    client.notify(
        "textDocument/didOpen",
        json!({ "textDocument": { "uri": URI, "languageId": "bg", "version": 0, "text": source } }),
    );
    let first = client.diagnostics();
    assert_eq!(first["diagnostics"], json!([]));
    let mut version = 0;
    c.bench_function("lsp_diagnostics_after_change", |b| {
        b.iter(|| {
            version += 1;
            let text = if version % 2 == 1 { &typo } else { &source };
            client.notify(
                "textDocument/didChange",
                json!({ "textDocument": { "uri": URI, "version": version },
                        "contentChanges": [{ "text": text }] }),
            );
            let d = client.diagnostics();
            assert_eq!(d["version"], version);
            assert_eq!(
                d["diagnostics"].as_array().unwrap().is_empty(),
                version % 2 == 0
            );
        })
    });
    // The clean text for the requests.
    version += 1;
    client.notify(
        "textDocument/didChange",
        json!({ "textDocument": { "uri": URI, "version": version },
                "contentChanges": [{ "text": source }] }),
    );
    client.diagnostics();
    let last = source.lines().count() - 1;
    let position = json!({ "textDocument": { "uri": URI },
                           "position": { "line": last, "character": 16 } });
    c.bench_function("lsp_completion", |b| {
        b.iter(|| {
            let r = client.request("textDocument/completion", position.clone());
            assert!(!r["result"].as_array().unwrap().is_empty());
        })
    });
    let line = source
        .lines()
        .position(|l| l.contains("I i0 = m0"))
        .unwrap();
    let column = source.lines().nth(line).unwrap().find("m0 ;").unwrap();
    let position = json!({ "textDocument": { "uri": URI },
                           "position": { "line": line, "character": column } });
    c.bench_function("lsp_hover", |b| {
        b.iter(|| {
            let r = client.request("textDocument/hover", position.clone());
            assert!(r["result"]["contents"]["value"]
                .as_str()
                .unwrap()
                .contains("value"));
        })
    });
    assert!(client.shutdown().success());
}

criterion_group!(benches, bench);
criterion_main!(benches);
