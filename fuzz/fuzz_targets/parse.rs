//! Fuzzes the `.bg` parser and checker: any input must give a model or diagnostics, never a
//! panic, and every diagnostic must point inside the input and render.

#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    // The language is UTF-8 text; other bytes are not a parser input.
    let Ok(source) = std::str::from_utf8(data) else {
        return;
    };
    let parsed = cauer::lang::analyze(source);
    for d in &parsed.diagnostics {
        assert!(d.span.start <= d.span.end && d.span.end <= source.len());
        let _ = d.render("fuzz.bg", source);
    }
    // A single expression goes through the same grammar by another entry point.
    let _ = cauer::lang::parse_expr(source);
});
