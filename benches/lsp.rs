//! `cauer lsp` driven over its stdio on the 2,000-line model of `benches/check.rs` (criterion);
//! run with `cargo bench --bench lsp` (the release binary).
//!
//! - `lsp_diagnostics_after_change`: from writing a `didChange` (the whole text, alternately with
//!   and without a typo) to reading its `publishDiagnostics`. Goal: under 30 ms.
//! - `lsp_completion`: from writing a `completion` request in the step section to reading its
//!   response. Goal: under 10 ms.
//! - `lsp_hover`: the same for a hover on a parameter (after the first, whose elaboration makes
//!   the parameter values, every hover of an unchanged text is answered from them).

use criterion::{criterion_group, criterion_main, Criterion};
use serde_json::json;

mod common;
#[path = "../tests/lsp_client/mod.rs"]
mod lsp_client;

use common::large_model;
use lsp_client::Client;

const URI: &str = "file:///tmp/large.bg";

fn bench(c: &mut Criterion) {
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
