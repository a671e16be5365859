//! `cauer lsp` driven over its stdio with JSON-RPC, as an editor drives it: initialize, open,
//! change with a typo (the diagnostic of `cauer check` at its place), hover, definition,
//! references, completion, formatting, code actions, shutdown and exit; and bad input (an
//! unknown method, a position past the end, parameters of the wrong shape, a notification that
//! means nothing).

mod lsp_client;

use lsp_client::Client;
use serde_json::{json, Value};
use std::io::Write;

const URI: &str = "file:///tmp/strut.bg";

fn source() -> String {
    std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/submarine_actuator.bg"
    ))
    .unwrap()
}

fn open(client: &mut Client, text: &str) -> Value {
    client.notify(
        "textDocument/didOpen",
        json!({ "textDocument": { "uri": URI, "languageId": "bg", "version": 1, "text": text } }),
    );
    client.diagnostics()
}

/// The 0-based line and UTF-16 column of the first `needle` (ASCII before it) plus `delta`.
fn position_of(text: &str, needle: &str, delta: usize) -> Value {
    let offset = text.find(needle).unwrap() + delta;
    let line = text[..offset].matches('\n').count();
    let column = offset - text[..offset].rfind('\n').map_or(0, |k| k + 1);
    json!({ "line": line, "character": column })
}

fn at(text: &str, needle: &str, delta: usize) -> Value {
    json!({ "textDocument": { "uri": URI }, "position": position_of(text, needle, delta) })
}

#[test]
fn an_editor_session() {
    let mut client = Client::start(env!("CARGO_BIN_EXE_cauer"));
    let text = source();
    let first = open(&mut client, &text);
    assert_eq!(first["uri"], URI);
    assert_eq!(first["diagnostics"], json!([]), "the example is clean");

    // A typo: `B1` becomes `B11` in `R  Rm = B1`.
    let typo = text.replacen("R  Rm = B1", "R  Rm = B11", 1);
    client.notify(
        "textDocument/didChange",
        json!({ "textDocument": { "uri": URI, "version": 2 }, "contentChanges": [{ "text": typo }] }),
    );
    let published = client.diagnostics();
    assert_eq!(published["version"], 2);
    let diags = published["diagnostics"].as_array().unwrap();
    let report = cauer::model::check("strut.bg", &typo);
    assert_eq!(diags.len(), report.diagnostics.len(), "{diags:?}");
    let d = &diags[0];
    assert_eq!(d["code"], report.diagnostics[0].code);
    let message = d["message"].as_str().unwrap();
    assert_eq!(
        message.lines().next().unwrap(),
        report.diagnostics[0].message
    );
    let start = position_of(&typo, "B11", 0);
    assert_eq!(d["range"]["start"], start, "{d}");
    assert_eq!(
        d["range"]["end"]["character"].as_u64().unwrap(),
        start["character"].as_u64().unwrap() + 3
    );
    assert_eq!(
        (report.diagnostics[0].line, report.diagnostics[0].column),
        (
            start["line"].as_u64().unwrap() as usize + 1,
            start["character"].as_u64().unwrap() as usize + 1
        ),
        "the place of `cauer check`"
    );
    assert_eq!(d["severity"], 1);
    assert!(d["codeDescription"]["href"]
        .as_str()
        .unwrap()
        .contains("language.md"));

    // The quick fix of the "did you mean" hint.
    let range = d["range"].clone();
    let actions = client.request(
        "textDocument/codeAction",
        json!({ "textDocument": { "uri": URI }, "range": range, "context": { "diagnostics": [] } }),
    );
    let action = &actions["result"][0];
    assert_eq!(action["kind"], "quickfix", "{actions}");
    assert_eq!(action["edit"]["changes"][URI][0]["newText"], "B1");

    // Back to the clean text for the questions.
    client.notify(
        "textDocument/didChange",
        json!({ "textDocument": { "uri": URI, "version": 3 }, "contentChanges": [{ "text": text }] }),
    );
    assert_eq!(client.diagnostics()["diagnostics"], json!([]));

    let hover = client.request("textDocument/hover", at(&text, "R  Rm = B1", 8));
    let value = hover["result"]["contents"]["value"].as_str().unwrap();
    assert!(value.contains("param B1 = 2e5 N*m*s/rad"), "{value}");
    assert!(value.contains("value: `200000`"), "{value}");
    assert!(value.contains("unit: `N*m*s/rad`"), "{value}");

    let def = client.request("textDocument/definition", at(&text, "R  Rm = B1", 8));
    assert_eq!(def["result"]["uri"], URI);
    assert_eq!(
        def["result"]["range"]["start"],
        position_of(&text, "B1 = 2e5", 0)
    );

    let refs = client.request(
        "textDocument/references",
        json!({ "textDocument": { "uri": URI }, "position": position_of(&text, "B1 = 2e5", 0),
                "context": { "includeDeclaration": true } }),
    );
    assert!(refs["result"].as_array().unwrap().len() >= 2, "{refs}");

    let completion = client.request("textDocument/completion", at(&text, "check passivity", 0));
    let labels: Vec<&str> = completion["result"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["label"].as_str().unwrap())
        .collect();
    for w in ["synthesize", "realize", "param", "plot"] {
        assert!(labels.contains(&w), "{w}: {labels:?}");
    }

    let symbols = client.request(
        "textDocument/documentSymbol",
        json!({ "textDocument": { "uri": URI } }),
    );
    assert!(symbols["result"]
        .as_array()
        .unwrap()
        .iter()
        .any(|s| s["name"] == "shaft"));

    // Formatting a clean example changes nothing; a badly spaced line is respaced.
    let fmt = client.request(
        "textDocument/formatting",
        json!({ "textDocument": { "uri": URI }, "options": { "tabSize": 2, "insertSpaces": true } }),
    );
    assert_eq!(fmt["result"], json!([]), "{fmt}");
    let messy = text.replacen("param Js = 20000", "param   Js =    20000", 1);
    client.notify(
        "textDocument/didChange",
        json!({ "textDocument": { "uri": URI, "version": 4 }, "contentChanges": [{ "text": messy }] }),
    );
    let fmt = client.request(
        "textDocument/formatting",
        json!({ "textDocument": { "uri": URI }, "options": { "tabSize": 2, "insertSpaces": true } }),
    );
    let edit = &fmt["result"][0];
    assert_eq!(
        edit["newText"].as_str().unwrap(),
        cauer::lang::format_source(&messy).unwrap()
    );
    assert!(client.shutdown().success());
}

#[test]
fn bad_input_gets_errors_not_crashes() {
    let mut client = Client::start(env!("CARGO_BIN_EXE_cauer"));
    let text = source();
    open(&mut client, &text);
    let r = client.request("textDocument/noSuchThing", json!({}));
    assert_eq!(r["error"]["code"], -32601, "{r}");
    let r = client.request("textDocument/hover", json!({ "nonsense": true }));
    assert_eq!(r["error"]["code"], -32602, "{r}");
    // Positions past the end of a line and of the file.
    for position in [
        json!({ "line": 2, "character": 10000 }),
        json!({ "line": 99999, "character": 3 }),
    ] {
        let params = json!({ "textDocument": { "uri": URI }, "position": position });
        for method in [
            "textDocument/hover",
            "textDocument/definition",
            "textDocument/completion",
        ] {
            let r = client.request(method, params.clone());
            assert!(r["error"].is_null(), "{method}: {r}");
        }
    }
    // A document that is not open, and a notification that means nothing.
    let r = client.request(
        "textDocument/hover",
        json!({ "textDocument": { "uri": "file:///nowhere.bg" }, "position": { "line": 0, "character": 0 } }),
    );
    assert_eq!(r["result"], Value::Null);
    client.notify("textDocument/didChange", json!({ "garbage": 1 }));
    // Half-typed text: every prefix of a line-by-line typing session.
    let mut typed = String::new();
    for (k, line) in text.lines().take(40).enumerate() {
        typed.push_str(line);
        typed.push('\n');
        client.notify(
            "textDocument/didChange",
            json!({ "textDocument": { "uri": URI, "version": 10 + k },
                    "contentChanges": [{ "text": cut(&typed, typed.len() - line.len() / 2 - 1) }] }),
        );
    }
    let r = client.request("textDocument/hover", at(&typed, "param", 0));
    assert!(r["error"].is_null(), "{r}");
    // A formatting request on text `cauer fmt` refuses: an error, not a crash.
    client.notify(
        "textDocument/didChange",
        json!({ "textDocument": { "uri": URI, "version": 99 },
                "contentChanges": [{ "text": "cauer 1\nparam a = (\n" }] }),
    );
    let r = client.request(
        "textDocument/formatting",
        json!({ "textDocument": { "uri": URI }, "options": { "tabSize": 2, "insertSpaces": true } }),
    );
    assert_eq!(r["error"]["code"], -32803, "{r}");
    assert!(client.shutdown().success());
}

/// `text` cut at `end`, moved back to a character boundary.
fn cut(text: &str, mut end: usize) -> &str {
    while !text.is_char_boundary(end) {
        end -= 1;
    }
    &text[..end]
}

/// Several changes queued at once: only the newest is checked and published.
#[test]
fn queued_changes_publish_the_newest_only() {
    let mut client = Client::start(env!("CARGO_BIN_EXE_cauer"));
    // A long model, so that each check takes a while and the changes queue up.
    let mut text = source();
    for k in 0..2000 {
        text.push_str(&format!("param extra{k} = {k} kg\n"));
    }
    open(&mut client, &text);
    // Twenty changes and a request, written in one go.
    let mut batch = String::new();
    for k in 0..20 {
        let body = json!({ "jsonrpc": "2.0", "method": "textDocument/didChange",
            "params": { "textDocument": { "uri": URI, "version": 100 + k },
                        "contentChanges": [{ "text": text.replacen("= B1", &format!("= B1x{k}"), 1) }] } });
        let body = body.to_string();
        batch.push_str(&format!("Content-Length: {}\r\n\r\n{body}", body.len()));
    }
    client.stdin.write_all(batch.as_bytes()).unwrap();
    client.stdin.flush().unwrap();
    let mut versions = Vec::new();
    loop {
        let d = client.diagnostics();
        versions.push(d["version"].as_i64().unwrap());
        if versions.last() == Some(&119) {
            break;
        }
    }
    assert!(
        versions.len() < 20,
        "some checks were skipped: {versions:?}"
    );
    assert!(client.shutdown().success());
}

/// The flagship edited 400 times (a typo made and undone, a parameter changed): the server's
/// memory stays bounded (no analysis, text or diagnostic kept from an old text). The full run,
/// 10,000 edits and the 50 MB goal, is `cargo bench --bench lsp` (`lsp_memory_after_edits`).
#[test]
fn memory_stays_bounded_over_many_edits() {
    let mut client = Client::start(env!("CARGO_BIN_EXE_cauer"));
    let text = source();
    open(&mut client, &text);
    let mut make = |k: i64| lsp_client::flagship_edit(&text, k);
    client.edit_many(URI, 2, 100, &mut make);
    let warm = client.rss_kib();
    client.edit_many(URI, 102, 300, &mut make);
    let after = client.rss_kib();
    assert!(
        after < warm + 8 * 1024 && after < 50 * 1024,
        "the server grew from {warm} KiB to {after} KiB over 300 edits"
    );
    assert!(client.shutdown().success());
}

/// The sign hint of a `synthesize` step as a quick fix: the unknown solved from the response as
/// written is not positive real, with the flow taken leaving port 2 it is, and the code action
/// writes that relation.
#[test]
fn the_sign_hint_is_a_code_action() {
    let mut client = Client::start(env!("CARGO_BIN_EXE_cauer"));
    let text = "cauer 1\nchain c domain translational {\n  shunt 1\n  series unknown Z\n}\n\
                synthesize Z in c such that flow(port2)/flow(port1) = 1/(s + 1)\n";
    assert_eq!(open(&mut client, text)["diagnostics"], json!([]));
    let line =
        json!({ "start": { "line": 5, "character": 3 }, "end": { "line": 5, "character": 3 } });
    let actions = client.request(
        "textDocument/codeAction",
        json!({ "textDocument": { "uri": URI }, "range": line, "context": { "diagnostics": [] } }),
    );
    let action = &actions["result"][0];
    assert_eq!(action["kind"], "quickfix", "{actions}");
    let edit = &action["edit"]["changes"][URI][0];
    assert_eq!(edit["newText"], "flow_out(port2)/flow(port1) = 1/(s + 1)");
    assert_eq!(
        edit["range"],
        json!({ "start": { "line": 5, "character": 28 }, "end": { "line": 5, "character": 63 } })
    );
    // With the relation written so, no action is offered.
    let fixed = text.replace("flow(port2)", "flow_out(port2)");
    client.notify(
        "textDocument/didChange",
        json!({ "textDocument": { "uri": URI, "version": 2 }, "contentChanges": [{ "text": fixed }] }),
    );
    client.diagnostics();
    let actions = client.request(
        "textDocument/codeAction",
        json!({ "textDocument": { "uri": URI }, "range": line, "context": { "diagnostics": [] } }),
    );
    assert_eq!(actions["result"], json!([]), "{actions}");
    assert!(client.shutdown().success());
}
