//! The table of diagnostic codes (`cauer::lang::explain::CODES`) against the code: every code
//! the sources can report has an entry, every entry's example produces its code, the table of
//! `docs/language.md` is the library's, and `cauer explain` prints them.

use cauer::lang::explain::{self, CodeDoc, CODES};
use std::path::{Path, PathBuf};
use std::process::Command;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// Every `.rs` file under `dir`, sorted.
fn rust_files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for path in entries {
        if path.is_dir() {
            out.extend(rust_files(&path));
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
    out
}

/// The string literals of `text` that look like diagnostic codes: `"E020"`, `"B001"`, a letter
/// of `EWPBR` and three digits between double quotes.
fn code_literals(text: &str) -> Vec<String> {
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    for i in 0..bytes.len().saturating_sub(5) {
        let window = &bytes[i..i + 6];
        if window[0] == b'"'
            && b"EWPBR".contains(&window[1])
            && window[2..5].iter().all(u8::is_ascii_digit)
            && window[5] == b'"'
        {
            out.push(text[i + 1..i + 5].to_string());
        }
    }
    out
}

/// Every code literal of the library's and the binary's sources, with the file it is in. The
/// table itself (`src/lang/explain/codes.rs`, whose tests also name codes that do not exist) is left
/// out. A code added anywhere in `src/` without an entry fails
/// [`every_code_in_the_sources_has_an_entry`].
fn codes_in_sources() -> Vec<(String, String)> {
    let src = Path::new(ROOT).join("src");
    let mut out = Vec::new();
    for file in rust_files(&src) {
        if file.to_string_lossy().contains("lang/explain/") {
            continue;
        }
        let text = std::fs::read_to_string(&file).unwrap();
        let name = file.strip_prefix(ROOT).unwrap().display().to_string();
        for code in code_literals(&text) {
            out.push((code, name.clone()));
        }
    }
    out
}

#[test]
fn the_scan_finds_the_codes_of_every_layer() {
    // The scan must see the codes where they are made, or the next test proves nothing.
    let found = codes_in_sources();
    for (code, file) in [
        ("E001", "src/lang/diagnostic/mod.rs"),
        ("W047", "src/lang/diagnostic/mod.rs"),
        ("E056", "src/lang/diagnostic/mod.rs"),
        ("B001", "src/bondgraph/elaborate.rs"),
        ("B008", "src/bondgraph/elaborate.rs"),
        ("P001", "src/model/load.rs"),
    ] {
        assert!(
            found.iter().any(|(c, f)| c == code && f == file),
            "{code} not found in {file}"
        );
    }
    // The runner's codes (R001 today; it may give each cause of a failure its own).
    assert!(
        found
            .iter()
            .any(|(c, f)| c.starts_with('R') && f.starts_with("src/model/")),
        "no R code found in src/model/"
    );
    assert_eq!(
        code_literals("x \"E020\" \"E02\" \"Q020\" \"B0071\""),
        ["E020"]
    );
}

#[test]
fn every_code_in_the_sources_has_an_entry() {
    let missing: Vec<String> = codes_in_sources()
        .into_iter()
        .filter(|(code, _)| explain::explain(code).is_none())
        .map(|(code, file)| format!("{code} ({file})"))
        .collect();
    assert!(
        missing.is_empty(),
        "codes without an entry in src/lang/explain/codes.rs (CODES): {missing:?}"
    );
}

#[test]
fn every_entry_is_a_code_of_the_sources() {
    let found = codes_in_sources();
    for d in CODES {
        assert!(
            found.iter().any(|(c, _)| c == d.code),
            "{} is in CODES but no source file reports it",
            d.code
        );
    }
}

#[test]
fn every_kind_of_the_checker_has_an_entry() {
    // The constructed kinds, as a second guard beside the scan: the checker's codes come from
    // `DiagnosticKind::code`.
    use cauer::lang::ast::{Domain, Span};
    use cauer::lang::DiagnosticKind::*;
    let s = || String::from("x");
    let kinds = [
        Syntax {
            expected: vec![],
            found: s(),
        },
        TooDeep { limit: 1 },
        TooLong { limit: 1 },
        DomainMismatch {
            from: s(),
            from_domain: Domain::Electrical,
            to: s(),
            to_domain: Domain::Rotational,
        },
        UnterminatedString,
        UnclosedBlock { block: s() },
        UnmatchedBrace,
        NestedBlock,
        UnknownStatement {
            word: s(),
            suggestion: None,
        },
        MisplacedStatement {
            statement: s(),
            belongs: s(),
        },
        MissingHeader,
        UnsupportedVersion { found: s() },
        MisplacedHeader,
        DuplicateModel,
        UnknownName {
            name: s(),
            what: s(),
            suggestion: None,
        },
        DuplicateName {
            name: s(),
            first: Span::new(0, 0),
        },
        UnknownItem {
            name: s(),
            expected: s(),
        },
        UnknownBuiltin { name: s() },
        UnknownArgument {
            function: s(),
            argument: s(),
        },
        MissingArgument {
            function: s(),
            argument: s(),
        },
        UnknownOption {
            what: s(),
            found: s(),
            expected: vec![],
        },
        BadPlotOption {
            option: s(),
            reason: s(),
        },
        UnknownDomain { found: s() },
        CyclicParameter { cycle: vec![] },
        ReservedName { name: s() },
        WrongItemKind {
            name: s(),
            expected: s(),
            found: s(),
        },
        MissingValue {
            element: s(),
            kind: s(),
        },
        DanglingBond {
            name: s(),
            suggestion: None,
        },
        UnbondedElement { name: s() },
        PortUsedTwice {
            bond: s(),
            first: Span::new(0, 0),
        },
        SingleBondJunction { name: s() },
        TwoPortBondCount {
            name: s(),
            kind: s(),
            count: 1,
        },
        OnePortBondCount {
            name: s(),
            kind: s(),
            count: 2,
        },
        SelfBond { name: s() },
        TwoPortDirection { name: s() },
        CyclicChain { cycle: vec![] },
        UnknownUnit { symbol: s() },
        DimensionMismatch {
            what: s(),
            expected: s(),
            found: s(),
        },
        IncompatibleTerms {
            left: s(),
            right: s(),
        },
        NumberTooLarge { text: s() },
        UnitExponentTooLarge { limit: 1 },
        ConflictingOption {
            option: s(),
            with: s(),
            first: Span::new(0, 0),
        },
        InvalidValue {
            what: s(),
            found: s(),
            expected: s(),
        },
    ];
    for kind in &kinds {
        let doc = explain::explain(kind.code())
            .unwrap_or_else(|| panic!("{} ({kind:?}) has no entry", kind.code()));
        let severity = cauer::lang::Diagnostic::new(kind.clone(), Span::new(0, 0)).severity();
        assert_eq!(doc.severity, severity, "{}", doc.code);
    }
    // Every E and W entry is one of these kinds.
    for d in CODES.iter().filter(|d| d.stage() == "check") {
        assert!(
            kinds.iter().any(|k| k.code() == d.code),
            "{} is not a DiagnosticKind's code",
            d.code
        );
    }
}

#[test]
fn every_run_code_has_an_entry_with_its_cause() {
    // The runner's table of run-time codes and this table cannot drift: the title of an `R`
    // entry is the cause in `model::statements::RUN_CODES`, and every entry is in that table.
    let run_codes = &cauer::model::statements::RUN_CODES;
    for rc in run_codes {
        let doc = explain::explain(rc.code)
            .unwrap_or_else(|| panic!("{} of RUN_CODES has no entry in CODES", rc.code));
        assert_eq!(doc.title, rc.cause, "{}", rc.code);
    }
    for d in CODES.iter().filter(|d| d.stage() == "run") {
        assert!(
            run_codes.iter().any(|rc| rc.code == d.code),
            "{} is not in RUN_CODES",
            d.code
        );
    }
}

/// Whether `doc`'s example produces its code; `Err` says what happened instead.
fn example_gives_its_code(doc: &CodeDoc, example: &str) -> Result<(), String> {
    let file = format!("{}.bg", doc.code);
    if doc.stage() == "run" {
        let loaded = cauer::model::load(&file, example)
            .map_err(|e| format!("the example does not load:\n{e}"))?;
        let run = cauer::model::run(&loaded, &cauer::model::RunOptions { figures: false });
        let codes: Vec<&str> = run
            .steps
            .iter()
            .filter_map(|s| match &s.outcome {
                cauer::model::StepOutcome::Failed { diagnostic, .. } => {
                    Some(diagnostic.code.as_str())
                }
                _ => None,
            })
            .collect();
        return if codes.contains(&doc.code) {
            Ok(())
        } else {
            Err(format!("the failed steps have the codes {codes:?}"))
        };
    }
    let report = cauer::model::check(&file, example);
    let codes: Vec<&str> = report.diagnostics.iter().map(|d| d.code.as_str()).collect();
    if codes.contains(&doc.code) {
        return Ok(());
    }
    if doc.stage() == "elaboration" {
        // `cauer check` leaves out an elaboration error where the checker reported one at the
        // same place; the elaboration itself still gives it.
        use cauer::bondgraph::elaborate::{elaborate, ParameterMode};
        let model = cauer::lang::parse(example)
            .model
            .ok_or("not a cauer model")?;
        let env = cauer::model::plant_env(&model).map_err(|e| e.to_string())?;
        let (_, diagnostics) = elaborate(&model, ParameterMode::Numeric, env);
        if diagnostics.iter().any(|d| d.code() == doc.code) {
            return Ok(());
        }
    }
    Err(format!("`cauer check` gives {codes:?}"))
}

#[test]
fn every_example_produces_its_code() {
    let mut wrong = Vec::new();
    for d in CODES {
        match d.example {
            Some(example) => {
                if let Err(why) = example_gives_its_code(d, example) {
                    wrong.push(format!("{}: {why}", d.code));
                }
            }
            // An expression of 1001 operators does not fit in an example, and a defect of cauer
            // has none by definition.
            None => assert!(
                ["E009", "R001", "R099"].contains(&d.code),
                "{} has no example",
                d.code
            ),
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

#[test]
fn a_fixed_model_gives_no_such_code() {
    // The test above can fail: an example whose mistake is corrected no longer gives the code.
    let doc = explain::explain("E020").unwrap();
    let fixed = doc.example.unwrap().replace("Jmm", "Js");
    assert!(example_gives_its_code(doc, &fixed).is_err());
    // A run-time example whose step succeeds gives no code either.
    let doc = CODES.iter().find(|d| d.stage() == "run").unwrap();
    let fixed = "cauer 1\nparam Z = (s + 1)/(s + 2)\nrealize Z form foster1\n";
    assert!(example_gives_its_code(doc, fixed).is_err());
}

/// The first and last lines of the generated table in `docs/language.md`.
const TABLE_BEGIN: &str = "<!-- The table of codes is generated from src/lang/explain/codes.rs: tests/explain.rs checks it, CAUER_BLESS_DOCS=1 rewrites it. -->";
const TABLE_END: &str = "<!-- End of the table of codes. -->";

#[test]
fn the_table_of_the_language_reference_is_the_librarys() {
    let path = Path::new(ROOT).join("docs/language.md");
    let text = std::fs::read_to_string(&path).unwrap();
    let begin = text.find(TABLE_BEGIN).expect("the table's first marker") + TABLE_BEGIN.len();
    let end = text[begin..]
        .find(TABLE_END)
        .expect("the table's last marker")
        + begin;
    let expected = format!("\n\n{}\n", explain::markdown_table());
    if text[begin..end] == expected {
        return;
    }
    if std::env::var_os("CAUER_BLESS_DOCS").is_some() {
        let updated = format!("{}{expected}{}", &text[..begin], &text[end..]);
        std::fs::write(&path, updated).unwrap();
        return;
    }
    panic!(
        "the table of codes in docs/language.md differs from src/lang/explain/codes.rs; run with \
         CAUER_BLESS_DOCS=1 to rewrite it, or paste this between the markers:\n{expected}"
    );
}

fn cauer(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_cauer"))
        .args(args)
        .output()
        .expect("the cauer binary runs")
}

#[test]
fn cauer_explain_prints_one_code_or_all() {
    let out = cauer(&["explain", "e020"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(text, explain::explain("E020").unwrap().render());
    assert!(text.starts_with("E020: unknown name\n"), "{text}");

    let out = cauer(&["explain"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert_eq!(text.lines().count(), CODES.len() + 1);
    for (line, d) in text.lines().zip(CODES) {
        assert!(
            line.starts_with(&format!("{}  {}", d.code, d.kind())) && line.ends_with(d.title),
            "{line}"
        );
    }

    let out = cauer(&["explain", "B007", "--json"]);
    assert!(out.status.success());
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["code"], "B007");
    assert_eq!(v["severity"], "warning");
    assert_eq!(v["stage"], "elaboration");
    assert!(v["example"].as_str().unwrap().starts_with("cauer 1\n"));

    let out = cauer(&["explain", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v.as_array().unwrap().len(), CODES.len());
}

#[test]
fn cauer_explain_of_an_unknown_code_suggests_one() {
    let out = cauer(&["explain", "E0200"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(out.stdout.is_empty());
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(
        err,
        "error: no diagnostic code `E0200`; did you mean `E020`?\n"
    );
    let help = cauer(&["explain", "--help"]);
    assert!(help.status.success());
    assert!(String::from_utf8(help.stdout)
        .unwrap()
        .contains("cauer explain E020"));
}
