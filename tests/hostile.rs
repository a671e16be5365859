//! Hostile input: the command lines and files that once crashed, hung or printed a wrong answer
//! as right (issue 14), each run under a watchdog with its expected exit status and message, and
//! a property-based fuzz of the whole expression pipeline with a fixed budget.
//!
//! # Running the fuzz longer
//! The proptest fuzz below runs `FUZZ_CASES` cases in `cargo test` (a few seconds). For a longer
//! campaign set `PROPTEST_CASES`, for example
//! `PROPTEST_CASES=20000 cargo test --release --test hostile pipeline_fuzz`; a failure is
//! shrunk to a minimal input and recorded in `tests/hostile.proptest-regressions`. The same
//! variable sets the cases of `bg_pipeline_fuzz`, which sends line edits of the example models
//! through check, load and run (12 cases by default). The
//! `.bg`-file corpus is in `tests/data/err/` (with snapshots in `tests/snapshots/`, checked by
//! `tests/parser.rs`); the libFuzzer target of the parser is in `fuzz/`.

use proptest::prelude::*;
use std::io::Read;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// The time every command must finish in (the issue's budget, in a release build; debug builds
/// on a loaded machine get a margin).
const BUDGET: Duration = Duration::from_secs(30);

struct Run {
    code: Option<i32>,
    stdout: String,
    stderr: String,
    elapsed: Duration,
}

/// Runs `cauer args...` and kills it when it exceeds [`BUDGET`] (which fails the test).
fn run(args: &[&str]) -> Run {
    let start = Instant::now();
    let mut child = Command::new(env!("CARGO_BIN_EXE_cauer"))
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the cauer binary runs");
    let mut out = child.stdout.take().expect("piped");
    let mut err = child.stderr.take().expect("piped");
    let reader = std::thread::spawn(move || {
        let mut o = String::new();
        let _ = out.read_to_string(&mut o);
        o
    });
    let ereader = std::thread::spawn(move || {
        let mut e = String::new();
        let _ = err.read_to_string(&mut e);
        e
    });
    let code = loop {
        if let Some(status) = child.try_wait().expect("waits") {
            break status.code();
        }
        if start.elapsed() > BUDGET {
            let _ = child.kill();
            let _ = child.wait();
            panic!("`cauer {}` ran longer than {BUDGET:?}", args.join(" "));
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    Run {
        code,
        stdout: reader.join().unwrap_or_default(),
        stderr: ereader.join().unwrap_or_default(),
        elapsed: start.elapsed(),
    }
}

/// Asserts the exit status and that `needle` is in stderr (or stdout for status 0).
fn expect(args: &[&str], code: i32, needle: &str) -> Run {
    let r = run(args);
    let shown: String = args.join(" ").chars().take(120).collect();
    assert_eq!(
        r.code,
        Some(code),
        "`cauer {shown}`: stdout {} stderr {}",
        r.stdout.chars().take(500).collect::<String>(),
        r.stderr.chars().take(500).collect::<String>()
    );
    let text = format!("{}{}", r.stdout, r.stderr);
    assert!(
        text.contains(needle),
        "`cauer {shown}`: expected `{needle}` in {}",
        text.chars().take(1000).collect::<String>()
    );
    // Nothing that is not a number is printed as a result (`inf` is printed only as a limit).
    assert!(!r.stdout.contains("NaN"), "`cauer {shown}` printed NaN");
    r
}

fn write_temp(name: &str, text: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("cauer-hostile-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn long_operator_chains_are_located_errors_not_stack_overflows() {
    for op in ["-", "/"] {
        let long = vec!["1"; 20_000].join(op);
        let r = expect(
            &["tf", &long],
            1,
            "expression chains more than 1000 operators",
        );
        assert!(r.stderr.contains("E009") && r.stderr.contains("<EXPR>:1:"));
        // The quoted line is a window, not the whole 40 KB line.
        assert!(r.stderr.len() < 2_000, "{} bytes of stderr", r.stderr.len());
    }
    // Long sums and products are balanced trees: evaluated, not refused.
    expect(&["tf", &vec!["1"; 20_000].join("+")], 0, "20000");
    expect(&["tf", &vec!["1"; 20_000].join("*")], 0, "1");
    let tower = vec!["s"; 500].join("^");
    expect(&["tf", &tower], 1, "nests deeper than 64 levels");
    // A written-out polynomial of 20,000 terms (degree 99, signs mixed) is an ordinary input,
    // on the command line and in a `.bg` file under `check` (the degree is kept low because
    // `tf` computes the roots, about 20 s at degree 999 in a debug build).
    let flat: Vec<String> = (0..20_000)
        .map(|k| {
            format!(
                "{}{}*s^{}",
                if k % 3 == 1 { "-" } else { "" },
                k % 7 + 1,
                k % 100
            )
        })
        .collect();
    let poly = flat.join(" + ");
    // (A command-line argument has at most 128 KiB: 5,000 terms there.)
    let r = expect(&["tf", &flat[..5000].join(" + ")], 0, "degree 99");
    assert!(r.elapsed < Duration::from_secs(20), "{:?}", r.elapsed);
    let file = write_temp("poly20k.bg", &format!("cauer 1\nparam a = {poly}\n"));
    expect(&["check", file.to_str().unwrap()], 0, "");
    let long = vec!["1"; 20_000].join("-");
    let file = write_temp("chain.bg", &format!("cauer 1\nparam a = {long}\n"));
    expect(&["check", file.to_str().unwrap()], 1, "E009");
}

#[test]
fn sizes_are_limited_before_the_work() {
    expect(
        &["tf", "((s^1000)^1000)^1000"],
        1,
        "above the limit of 1000 (`cauer::limits::MAX_DEGREE`)",
    );
    expect(
        &["tf", "(s+1)^1001"],
        1,
        "above the limit of 1000 (`cauer::limits::MAX_EXPONENT`)",
    );
    expect(&["tf", "((s+1)^40)^40"], 1, "cauer::limits::MAX_DEGREE");
    let file = write_temp(
        "power.bg",
        "cauer 1\nparam K = 2\nparam a = K*s^999 + 1\nparam b = (a*a)^3\n",
    );
    expect(&["check", file.to_str().unwrap()], 1, "MAX_DEGREE");
    let file = write_temp(
        "terms.bg",
        "cauer 1\nparam a\nparam b\nparam c\nparam d\nparam e\nparam f\n\
         param z = (a+b+c+d+e+f+s)^60\n",
    );
    let r = run(&["check", file.to_str().unwrap()]);
    assert!(r.elapsed < BUDGET);
    expect(
        &["simulate", "sea-state", "--duration", "1e12"],
        1,
        "cauer::limits::MAX_SIMULATION_STEPS",
    );
}

#[test]
fn no_wrong_number_is_printed_as_right() {
    // A pole is reported as a pole, and the other frequencies keep their values.
    expect(&["tf", "1/s", "--at", "0"], 0, "F(j0) = pole");
    let r = expect(
        &["tf", "1/(s^2+4)", "--at", "2", "--at", "1"],
        0,
        "F(j2) = pole",
    );
    assert!(r.stdout.contains("F(j1) = 0.333333"), "{}", r.stdout);
    expect(
        &["tf", "(s+1)/(s+2)", "--at", "nan"],
        1,
        "must be a finite number",
    );
    expect(
        &["tf", "(s+1)/(s+2)", "--at", "inf"],
        1,
        "must be a finite number",
    );
    // A value beyond f64 is reported at its frequency (no number printed), the others kept.
    let r = expect(
        &["tf", "1e300*s^3", "--at", "1e10", "--at", "1"],
        0,
        "beyond the range",
    );
    assert!(r.stdout.contains("F(j1) = "), "{}", r.stdout);
    let r = expect(
        &["tf", "(s+1)/(s+2)", "--at", "1e200", "--json"],
        0,
        "\"at\"",
    );
    let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    assert_eq!(v["at"][0]["magnitude"].as_f64(), Some(1.0));
    // A multiple pole is one pole with its multiplicity, exactly at -1.
    let r = expect(&["tf", "1/(s+1)^20", "--json"], 0, "poles_distinct");
    let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    assert_eq!(v["poles_distinct"][0]["multiplicity"], 20);
    assert_eq!(v["poles_distinct"][0]["value"][0].as_f64(), Some(-1.0));
    assert_eq!(v["poles"].as_array().map(Vec::len), Some(20));
    expect(&["tf", "(s-2)^3*(s^2+1)^2"], 0, "2 (multiplicity 3)");
}

#[test]
fn reduce_scales_the_axis_test_per_pole() {
    let r = run(&["reduce", "1/((s+1)*(s+1e10))", "--order", "1"]);
    assert!(
        !r.stderr.contains("imaginary axis"),
        "the pole -1 is far from the axis: {}",
        r.stderr
    );
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    expect(
        &["reduce", "1/((s^2+1)*(s+2))", "--order", "1"],
        1,
        "imaginary axis",
    );
}

#[test]
fn passivity_exit_status_is_the_verdict() {
    expect(&["passivity", "(s+1)/(s+2)"], 0, "verdict: positive real");
    expect(&["passivity", "(s-1)/(s+2)"], 1, "");
    expect(&["passivity", "(s-1)/(s+2)", "--json"], 1, "");
    expect(&["passivity", "1/(s+"], 2, "expected an expression");
}

#[test]
fn exact_algebra_is_fast_or_a_named_limit() {
    // One pole of multiplicity 1000: a Taylor shift, and the term decided by its degrees.
    let r = expect(&["pfe", "1/(s+1)^1000"], 0, "differ by more than one");
    assert!(r.stdout.contains("1/(s + 1)^1000"), "{}", r.stdout.len());
    // A thousand terms, each with a residue from the Taylor shift.
    let r = expect(&["pfe", "(s+1)^1000/(s+2)^1000", "--json"], 0, "real_pole");
    let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    assert_eq!(v["terms"].as_array().map(Vec::len), Some(1001));
    // Several factors of high multiplicity: refused before the extended Euclid.
    expect(
        &["pfe", "1/((s+1)^120*(s+2)^120)"],
        1,
        "above the limit of 15000 (`cauer::limits::MAX_PFE_COST`)",
    );
    // The exact positive-real test: refused by its cost estimate, at any size above it.
    for k in [150, 1000] {
        let f = format!("(s+1)^{k}/(s+2)^{k}");
        let r = expect(&["passivity", &f], 2, "cauer::limits::MAX_POSITIVITY_COST");
        assert!(r.stderr.contains(&format!("degree {k}")), "{}", r.stderr);
    }
    // Below it the test runs (and the verdict is the exit status: the 40th power of a
    // positive-real function has a phase beyond 90 degrees).
    expect(&["passivity", "(s+1)^40/(s+2)^40"], 1, "NOT positive real");
    expect(
        &["passivity", "(s+1)^10*(s+3)^10/((s+2)^10*(s+3)^10)"],
        1,
        "verdict",
    );
}

#[test]
fn exponential_cases_finish() {
    for n in [18, 20, 24] {
        let f = format!("1/(s^{n}+s+1)");
        expect(&["passivity", &f], 1, "NOT positive real");
        expect(&["pfe", &f], 0, "partial fractions");
    }
    // (s+1)^n / (s+2)^n in a parameter: a univariate gcd.
    let file = write_temp("gcd.bg", "cauer 1\nparam Z = (s+1)^40/(s+2)^40\n");
    expect(&["check", file.to_str().unwrap()], 0, "0 error(s)");
}

#[test]
fn a_closed_stdout_is_a_normal_end() {
    for args in [
        vec!["tf", "(s+1)^300"],
        vec!["pfe", "(s+1)^3/((s+2)^9*(s+3))"],
        vec!["tf", "(s+1)^200", "--json"],
    ] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_cauer"))
            .args(&args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        // Read one byte and close the pipe, as `| head -c 1` does.
        let mut out = child.stdout.take().unwrap();
        let mut one = [0u8; 1];
        let _ = out.read(&mut one);
        drop(out);
        let status = child.wait().unwrap();
        let mut err = String::new();
        child
            .stderr
            .take()
            .unwrap()
            .read_to_string(&mut err)
            .unwrap();
        assert_eq!(status.code(), Some(0), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}

#[test]
fn diagnostics_scale_with_their_number() {
    // One long line of many errors: each quotes a window of the line.
    let line: String = (0..5_000).map(|k| format!("param p{k} = ) ; ")).collect();
    let file = write_temp("line.bg", &format!("cauer 1\n{line}\n"));
    let r = run(&["check", file.to_str().unwrap()]);
    assert_eq!(r.code, Some(1));
    assert!(
        r.stderr.len() < 5_000 * 1_000,
        "{} bytes of stderr",
        r.stderr.len()
    );
    // A very long unknown name.
    let name = "x".repeat(100_000);
    let file = write_temp("name.bg", &format!("cauer 1\nparam a = {name}\n"));
    let r = run(&["check", file.to_str().unwrap()]);
    assert_eq!(r.code, Some(1));
    // The message names the word once; the "did you mean" search is bounded.
    assert!(r.stderr.len() < 1_000_000, "{} bytes", r.stderr.len());
    // Many dangling bonds. (20,000 still take about 2 s in a release build: each diagnostic's
    // line number is counted from the start of the file; a line index would make it linear.)
    let bonds: String = (0..3_000)
        .map(|k| format!("  bond a{k} -> b{k}\n"))
        .collect();
    let file = write_temp(
        "bonds.bg",
        &format!("cauer 1\nbondgraph g domain translational {{\n{bonds}}}\n"),
    );
    let r = run(&["check", file.to_str().unwrap()]);
    assert_eq!(r.code, Some(1));
}

#[test]
fn a_byte_order_mark_is_accepted() {
    let file = write_temp("bom.bg", "\u{feff}cauer 1\nparam a = 2\n");
    expect(&["check", file.to_str().unwrap()], 0, "0 error(s)");
}

#[test]
fn element_values_are_checked() {
    let file = write_temp(
        "zero.bg",
        "cauer 1\nbondgraph g domain translational {\n Se F\n 1 v\n I m = 0\n R r = 1\n \
         bond F -> v ; bond v -> m ; bond v -> r\n}\nderive state of g\n",
    );
    let r = run(&["state", file.to_str().unwrap()]);
    assert_ne!(r.code, Some(0), "{}", r.stdout);
    assert!(r.stderr.contains("value 0"), "{}", r.stderr);
    let file = write_temp(
        "s.bg",
        "cauer 1\nbondgraph g domain translational {\n Se F\n 1 v\n I m = s\n R r = 1/s\n \
         bond F -> v ; bond v -> m ; bond v -> r\n}\nderive state of g\n",
    );
    let r = run(&["state", file.to_str().unwrap()]);
    assert_ne!(r.code, Some(0), "{}", r.stdout);
    assert!(r.stderr.contains("depends on `s`"), "{}", r.stderr);
}

/// Random expressions built from a small grammar: numbers (huge and tiny ones included), `s`,
/// the operators and powers, nested a few levels.
fn expression() -> impl Strategy<Value = String> {
    let leaf = prop_oneof![
        Just("s".to_string()),
        (0u32..20).prop_map(|n| n.to_string()),
        Just("0".to_string()),
        Just("1e300".to_string()),
        Just("1e-300".to_string()),
        Just("0.1".to_string()),
    ];
    leaf.prop_recursive(4, 24, 3, |inner| {
        prop_oneof![
            (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("({a})+({b})")),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("({a})-({b})")),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("({a})*({b})")),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| format!("({a})/({b})")),
            (inner.clone(), -4i32..6).prop_map(|(a, n)| format!("({a})^{n}")),
            inner.prop_map(|a| format!("-({a})")),
        ]
    })
}

/// The number of fuzz cases run by `cargo test` (a few seconds in a debug build).
const FUZZ_CASES: u32 = 48;

proptest! {
    #![proptest_config(ProptestConfig {
        cases: std::env::var("PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(FUZZ_CASES),
        ..ProptestConfig::default()
    })]

    /// The library pipeline behind `tf`, `passivity` and `pfe` never panics, and never returns a
    /// non-finite value as a result.
    #[test]
    fn pipeline_fuzz(text in expression(), w in prop_oneof![Just(0.0), Just(1.0), Just(1e200), -1e3f64..1e3]) {
        use cauer::poly::{Poly, RationalFunction};
        let Ok(expr) = cauer::lang::parse_expr(&text) else { return Ok(()); };
        let Ok(f) = cauer::symbolic::eval_expr(&expr, &cauer::symbolic::Env::new()) else {
            return Ok(());
        };
        let (num, den) = f.to_univariate("s").expect("only s");
        let Ok(f) = RationalFunction::new(Poly::from_ascending(num), Poly::from_ascending(den)) else {
            return Ok(());
        };
        if let Ok(z) = f.value_on_axis(w) {
            prop_assert!(z.re.is_finite() && z.im.is_finite(), "{text} at {w}: {z}");
        }
        for (p, k) in f.poles_with_multiplicity() {
            prop_assert!(k >= 1);
            prop_assert!(p.re.is_finite() || f.den().degree_or_zero() > 0, "{text}: pole {p}");
        }
        if f.den().degree_or_zero() <= 12 && f.num().degree_or_zero() <= 12 {
            let report = cauer::passivity::is_positive_real(&f);
            let _ = report.positive_real;
            let pf = cauer::synthesis::partial_fractions(&f).unwrap();
            if pf.exact {
                prop_assert_eq!(pf.sum(), f.clone(), "{}", text);
            }
        }
    }
}

/// The stderr of a run with the temporary folder and the data folder replaced by fixed names,
/// for snapshots.
fn stable(text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("cauer-hostile-{}", std::process::id()));
    text.replace(dir.to_str().unwrap(), "<TMP>")
}

#[test]
fn many_diagnostics_are_linear_and_capped() {
    // 20,000 dangling bonds (40,000 errors; the elaboration is skipped once the checker fills
    // the report): one line index locates them all, and the text
    // shows the first `MAX_DIAGNOSTICS_SHOWN` with a count of the rest.
    let bonds: String = (0..20_000)
        .map(|k| format!("  bond a{k} -> b{k}\n"))
        .collect();
    let file = write_temp(
        "dangling.bg",
        &format!("cauer 1\nbondgraph g domain translational {{\n{bonds}}}\n"),
    );
    let r = run(&["check", file.to_str().unwrap()]);
    assert_eq!(r.code, Some(1));
    assert_eq!(
        r.stderr.matches("error[").count(),
        100,
        "{}",
        r.stderr.len()
    );
    let last = r.stderr.lines().last().unwrap_or_default().to_string();
    insta::assert_snapshot!("dangling_bonds_tail", stable(&last));
    // `--json` lists the same first `MAX_DIAGNOSTICS_SHOWN` and counts the rest.
    let r = run(&["check", "--json", file.to_str().unwrap()]);
    assert_eq!(r.code, Some(1));
    let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    assert_eq!(v["diagnostics"].as_array().map(Vec::len), Some(100));
    assert_eq!(v["errors"], 40_000);
    assert_eq!(v["omitted"], 39_900);
    // 20,000 and 200,000 unknown names: the "did you mean" searches are made only for the
    // diagnostics shown, within a budget; the first ones shown get theirs, in source order.
    for n in [20_000usize, 200_000] {
        let params: String = (0..n).map(|k| format!("param p{k} = q{k}\n")).collect();
        let file = write_temp("unknowns.bg", &format!("cauer 1\n{params}"));
        let r = run(&["check", file.to_str().unwrap()]);
        assert_eq!(r.code, Some(1));
        assert!(
            r.stderr.contains(&format!(
                "... and {} more diagnostic(s) not shown (limit \
                 `cauer::limits::MAX_DIAGNOSTICS_SHOWN` = 100)",
                n - 100
            )),
            "{}",
            r.stderr.len()
        );
        assert!(r.stderr.contains(&format!("has {n} error(s)")));
        assert_eq!(r.stderr.matches("error[").count(), 100);
        let first = r.stderr.find("unknown parameter `q0`").unwrap();
        let hint = r.stderr.find("did you mean `p0`?").unwrap();
        assert!(first < hint && hint < r.stderr.find("`q1`").unwrap());
        let r = run(&["check", "--json", file.to_str().unwrap()]);
        let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
        assert_eq!(v["diagnostics"].as_array().map(Vec::len), Some(100));
        assert_eq!(v["omitted"], n - 100);
        assert_eq!(v["diagnostics"][0]["hint"], "did you mean `p0`?");
    }
    // Unknown plants are searched in the same way: the plain hint past the budget.
    let plants: String = (0..5_000)
        .map(|k| format!("plant h{k} = hydro.control_surface(rho = 1010, area = 3, height = 2.5, arm = 0.15, speed = 8)\nparam k{k} = g{k}.stiffness\n"))
        .collect();
    let file = write_temp("plants.bg", &format!("cauer 1\n{plants}"));
    let r = run(&["check", "--json", file.to_str().unwrap()]);
    assert_eq!(r.code, Some(1));
    let v: serde_json::Value = serde_json::from_str(&r.stdout).unwrap();
    assert_eq!(v["diagnostics"].as_array().map(Vec::len), Some(100));
    assert_eq!(
        v["diagnostics"][0]["message"], "unknown plant `g0`",
        "{}",
        v["diagnostics"][0]
    );
}

#[test]
fn realizations_refuse_values_beyond_f64() {
    // A motor constant of 1e400 makes K_T^2/c overflow: named, not printed as `inf`.
    let r = expect(
        &["realize", "(s+1)/(s+2)", "--kt", "1e400"],
        1,
        "beyond the range of f64",
    );
    assert!(!r.stdout.contains("inf"));
    insta::assert_snapshot!("realize_kt_1e400", r.stderr);
    let r = expect(
        &["realize", "--num", "1e400,1", "--den", "1,2"],
        1,
        "beyond the range of f64",
    );
    insta::assert_snapshot!("realize_num_1e400", r.stderr);
    // Ordinary large values still realize.
    expect(
        &["realize", "(s+1)/(s+2)", "--kt", "1e100"],
        0,
        "verified: exact",
    );
    // The cost (degree and coefficient bits) is limited before any method runs.
    let r = expect(
        &["realize", "(s+1)^200/(s+2)^200"],
        1,
        "cauer::limits::MAX_REALIZATION_COST",
    );
    insta::assert_snapshot!("realize_degree_limit", r.stderr);
    // An LC impedance of degree 24 (once refused by a fixed degree limit of 20) realizes exactly.
    let num: Vec<String> = (0..12).map(|k| format!("(s^2+{})", 2 * k + 1)).collect();
    let den: Vec<String> = (1..12).map(|k| format!("(s^2+{})", 2 * k)).collect();
    let lc = format!("{}/(s*{})", num.join("*"), den.join("*"));
    expect(&["realize", &lc, "--form", "cauer1"], 0, "verified: exact");
    expect(&["realize", &lc, "--form", "foster2"], 0, "verified: exact");
    // Bott-Duffin doubles its work with each cycle: of degree 24 it is refused by its cost.
    expect(
        &["realize", &lc, "--form", "bott_duffin"],
        1,
        "cauer::limits::MAX_REALIZATION_COST",
    );
}

#[test]
fn twoport_values_are_exact_or_refused() {
    let r = expect(
        &["twoport", "series(1/s)", "--at", "0", "--at", "1"],
        0,
        "B = pole",
    );
    insta::assert_snapshot!("twoport_at_pole", r.stdout);
    expect(
        &["twoport", "series(s)", "--at", "nan"],
        1,
        "must be a finite number",
    );
    let r = expect(
        &["twoport", "series(1/(s+1))", "shunt(s)", "--at", "1e200"],
        0,
        "at s = j",
    );
    assert!(!r.stdout.contains("NaN") && !r.stdout.contains("inf"));
    let sections: Vec<String> = (0..150).map(|_| "series(s)".to_string()).collect();
    let mut args = vec!["twoport"];
    args.extend(sections.iter().map(String::as_str));
    let r = expect(&args, 1, "cauer::limits::MAX_TWOPORT_DEGREE");
    insta::assert_snapshot!("twoport_degree_limit", r.stderr);
    // The same limit for a chain of a `.bg` file, and `--at` exactly per entry there too.
    let sections: String = (0..200).map(|_| " series L*s\n shunt G\n").collect();
    let file = write_temp(
        "long_chain.bg",
        &format!(
            "cauer 1\nparam L = 1 H\nparam G = 1 S\nchain c domain electrical {{\n{sections}}}\n"
        ),
    );
    expect(
        &["tmatrix", file.to_str().unwrap()],
        1,
        "cauer::limits::MAX_TWOPORT_DEGREE",
    );
    let file = write_temp(
        "pole_chain.bg",
        "cauer 1\nparam C = 1 F\nparam G = 1 S\nchain c domain electrical {\n series 1/(C*s)\n shunt G\n}\n",
    );
    // A pole of one entry at one frequency is that entry's value: the other entries and
    // frequencies are kept (B = 1/(C s) has its pole at w = 0; A, C and D do not).
    let r = expect(
        &["tmatrix", file.to_str().unwrap(), "--at", "0", "--at", "1"],
        0,
        "B = pole",
    );
    assert!(r.stdout.contains("at s = j1:"), "{}", r.stdout);
    assert!(r.stdout.contains("D = 1 + 0j"), "{}", r.stdout);
    expect(
        &["tmatrix", file.to_str().unwrap(), "--at", "nan"],
        1,
        "finite",
    );
}

#[test]
fn huge_literals_and_powers_are_bounded() {
    let r = expect(
        &["tf", "1e-5000*s+1"],
        1,
        "cauer::limits::MAX_DECIMAL_EXPONENT",
    );
    insta::assert_snapshot!("decimal_exponent_limit", stable(&r.stderr));
    // At the limit the exact value is still quick (no big binary gcd on parsing).
    let r = expect(&["tf", "1e-4000*s+1"], 0, "degree 1");
    assert!(r.elapsed < Duration::from_secs(10));
    // `(K*s+1)^999` with a numeric K: a dense univariate power.
    expect(
        &["check", "tests/data/hostile/power_999.bg"],
        0,
        "0 error(s)",
    );
    // A limit of a quotient of powers in two variables: coprime by one evaluation.
    expect(
        &["run", "tests/data/hostile/limit_power.bg"],
        0,
        "positive real",
    );
}

#[test]
fn data_files_with_a_byte_order_mark() {
    expect(
        &["fit", "tests/data/hostile/bom.csv", "--order", "1"],
        0,
        "",
    );
    expect(
        &[
            "reduce",
            "--ss",
            "tests/data/hostile/bom_ss.json",
            "--order",
            "1",
        ],
        0,
        "",
    );
    // Too many samples are refused before the fit.
    let mut csv = String::from("w,re,im\n");
    for i in 0..100_001 {
        let w = 0.01 * (1.0 + i as f64 * 1e-3);
        csv.push_str(&format!("{w},1,0\n"));
    }
    let file = write_temp("many.csv", &csv);
    let r = expect(
        &["fit", file.to_str().unwrap(), "--order", "2"],
        1,
        "cauer::limits::MAX_FIT_SAMPLES",
    );
    insta::assert_snapshot!("fit_sample_limit", stable(&r.stderr));
}

/// The exit status and stderr of a corpus case, for its snapshot; progress lines of `run`
/// (which carry timings) are left out.
fn corpus_report(r: &Run) -> String {
    let stderr: Vec<&str> = r
        .stderr
        .lines()
        .filter(|l| !l.starts_with('[') && !l.starts_with("done in"))
        .collect();
    format!(
        "exit: {:?}\n--- stderr\n{}\n",
        r.code,
        stable(&stderr.join("\n"))
    )
}

/// Every file of `tests/data/hostile/corpus/`: `check_*.bg` under `cauer check`, `run_*.bg` under
/// `cauer run`, each with its snapshot (`corpus__NAME`); none may panic, hang, or print NaN.
#[test]
fn corpus_files() {
    let dir = "tests/data/hostile/corpus";
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "bg"))
        .collect();
    files.sort();
    assert!(files.len() >= 6, "{files:?}");
    for path in files {
        let stem = path.file_stem().unwrap().to_string_lossy().to_string();
        let command = if stem.starts_with("check_") {
            "check"
        } else {
            "run"
        };
        let shown = format!("{dir}/{stem}.bg");
        let r = run(&[command, &shown]);
        assert!(
            matches!(r.code, Some(0..=2)),
            "{shown}: {:?} {}",
            r.code,
            r.stderr
        );
        assert!(!r.stdout.contains("NaN"), "{shown}: {}", r.stdout);
        insta::assert_snapshot!(format!("corpus__{stem}"), corpus_report(&r));
    }
}

/// Every line of `tests/data/hostile/corpus/commands.txt`: a command line with its snapshot
/// (`corpus__NAME`); none may panic, hang, or print a non-finite number.
#[test]
fn corpus_commands() {
    let text = std::fs::read_to_string("tests/data/hostile/corpus/commands.txt").unwrap();
    let mut count = 0;
    for line in text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
    {
        let mut parts = line.split(" | ");
        let name = parts.next().unwrap().trim().to_string();
        let args: Vec<&str> = parts.map(str::trim).collect();
        let r = run(&args);
        assert!(
            matches!(r.code, Some(0..=2)),
            "{name}: {:?} {}",
            r.code,
            r.stderr
        );
        // (`||G - Gr||_inf` names a norm, not a value.)
        let printed = r.stdout.replace("||_inf", "||");
        for bad in ["NaN", "inf "] {
            assert!(!printed.contains(bad), "{name}: {}", r.stdout);
        }
        insta::assert_snapshot!(format!("corpus__{name}"), corpus_report(&r));
        count += 1;
    }
    assert!(count >= 16, "{count} commands");
}

#[test]
fn pole_classification_is_exact_before_the_reduction() {
    // An exactly stable pole next to a fast one is never called marginal.
    let r = expect(
        &["reduce", "1/((s+1e-8)*(s+1e8))", "--order", "1"],
        0,
        "order: 1",
    );
    assert!(!r.stderr.contains("marginally stable"), "{}", r.stderr);
    // Twelve decades apart with a pole between: the per-pole test passes all three.
    expect(
        &["reduce", "1e6/((s+1e-8)*(s+1)*(s+1e6))", "--order", "2"],
        0,
        "order: 2",
    );
    // A pole of multiplicity 900 is a named limit, not a bogus pole on the axis.
    let r = expect(
        &["reduce", "1/(s+1)^900", "--order", "2"],
        1,
        "cauer::limits::MAX_POLE_MULTIPLICITY",
    );
    assert!(!r.stderr.contains("imaginary axis"), "{}", r.stderr);
    // Multiplicities up to the limit reduce.
    expect(
        &["reduce", "1/((s+1)^16*(s+2)^16)", "--order", "2"],
        0,
        "order: 2",
    );
    // A right-half-plane pole too small for the numerical test is found exactly.
    expect(
        &["reduce", "1/((s-1e-9)*(s+1e9))", "--order", "1"],
        1,
        "1 root(s) in the right half plane",
    );
}

#[test]
fn simulation_lengths_are_limited_before_the_work() {
    for hold in ["1e9", "1e300", "inf"] {
        let r = run(&["simulate", "full-sweep", "--hold", hold]);
        assert_eq!(r.code, Some(1), "{hold}: {}", r.stderr);
        assert!(
            r.stderr.contains("MAX_SIMULATION_STEPS") || r.stderr.contains("finite"),
            "{hold}: {}",
            r.stderr
        );
        assert!(!r.stderr.contains("underflow"), "{}", r.stderr);
    }
}

/// The example models, whose lines the `.bg` pipeline fuzz mutates.
const EXAMPLES: [&str; 6] = [
    include_str!("../examples/submarine_actuator.bg"),
    include_str!("../examples/brune_biquadratic.bg"),
    include_str!("../examples/butterworth_filter.bg"),
    include_str!("../examples/suspension_strut.bg"),
    include_str!("../examples/elliptic_filter.bg"),
    include_str!("../examples/vibration_isolator.bg"),
];

/// Tokens of the language and hostile values, spliced into lines of an example.
const SPLICES: [&str; 16] = [
    "^1000",
    "1e400",
    "0",
    "-",
    "inf",
    ")",
    "(",
    "{",
    "}",
    ";",
    "\n",
    "1/(s+1)^20",
    "x",
    "s",
    " as ",
    ".",
];

/// An example with line edits: each `(line, op, token)` deletes the line, duplicates it, swaps it
/// with the next one, or splices a token into it.
fn mutate_lines(source: &str, edits: &[(usize, u8, usize, usize)]) -> String {
    let mut lines: Vec<String> = source.lines().map(str::to_string).collect();
    for &(at, op, token, col) in edits {
        if lines.is_empty() {
            break;
        }
        let i = at % lines.len();
        match op % 4 {
            0 => {
                lines.remove(i);
            }
            1 => {
                let copy = lines[i].clone();
                lines.insert(i, copy);
            }
            2 if i + 1 < lines.len() => lines.swap(i, i + 1),
            _ => {
                let line = &mut lines[i];
                let mut cut = col % (line.len() + 1);
                while !line.is_char_boundary(cut) {
                    cut -= 1;
                }
                line.insert_str(cut, SPLICES[token % SPLICES.len()]);
            }
        }
    }
    lines.join("\n") + "\n"
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: std::env::var("PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(12),
        ..ProptestConfig::default()
    })]

    /// Mutated examples go through parse, check, load and run (without figures) without a
    /// panic, and every diagnostic and every failed step is located inside the file.
    #[test]
    fn bg_pipeline_fuzz(
        which in 0usize..EXAMPLES.len(),
        edits in prop::collection::vec((any::<usize>(), any::<u8>(), any::<usize>(), any::<usize>()), 1..6)
    ) {
        let text = mutate_lines(EXAMPLES[which], &edits);
        let lines = text.lines().count().max(1);
        let report = cauer::model::check("fuzz.bg", &text);
        for d in &report.diagnostics {
            prop_assert!(d.line >= 1 && d.line <= lines + 1 && d.column >= 1, "{d:?}");
            prop_assert!(d.rendered.contains("fuzz.bg:"), "{}", d.rendered);
        }
        if report.errors == 0 {
            if let Ok(loaded) = cauer::model::load("fuzz.bg", &text) {
                let run = cauer::model::run(&loaded, &cauer::model::RunOptions { figures: false });
                for step in run.failures() {
                    prop_assert!(step.line >= 1 && step.line <= lines + 1, "{step:?}");
                }
            }
        }
    }
}

/// The hangs and aborts of issue 24, generated: each is refused at once by a named cost limit
/// or done well within its budget (generous bounds: these are bad-input tests, not speed tests).
#[test]
fn issue_24_hangs_are_limits_or_fast() {
    let check = |name: &str, text: &str, code: i32, needle: &str| {
        let file = write_temp(name, text);
        let r = expect(&["check", file.to_str().unwrap()], code, needle);
        assert!(
            r.elapsed < Duration::from_secs(25),
            "{name}: {:?}",
            r.elapsed
        );
    };
    // Nested powers of constants: estimated in bits before the power is formed.
    let r = expect(&["tf", "((10^1000)^1000)^1000"], 1, "MAX_COEFFICIENT_BITS");
    assert!(r.elapsed < Duration::from_secs(5), "{:?}", r.elapsed);
    check(
        "powers.bg",
        "cauer 1\nparam a = 10^1000\nparam b = a^1000\nparam c = b^1000\n",
        1,
        "MAX_COEFFICIENT_BITS",
    );
    // Chains that double 40 times (2^40 sections): counted before the expansion, one error.
    let mut text = String::from("cauer 1\nchain c0 {\n  series 1\n  shunt s\n}\n");
    for i in 1..=40 {
        text.push_str(&format!(
            "chain c{i} {{\n  chain c{}\n  chain c{}\n}}\n",
            i - 1,
            i - 1
        ));
    }
    text.push_str("derive tmatrix of c40\n");
    check("doubling.bg", &text, 1, "MAX_CHAIN_SECTIONS");
    // 50,000 resistors on one junction: linear checks, causality and graph building.
    let mut text =
        String::from("cauer 1\nbondgraph g domain electrical {\n  Se u\n  0 j\n  bond u -> j\n");
    for i in 0..50_000 {
        text.push_str(&format!("  R r{i} = {}\n  bond j -> r{i}\n", i + 1));
    }
    text.push_str("}\n");
    check("junction.bg", &text, 0, "0 error(s)");
    // 2,000 parameters each from the two before: big-integer sums without gcds.
    let mut text = String::from("cauer 1\nparam p0 = 1\nparam p1 = s\n");
    for k in 2..2000 {
        text.push_str(&format!("param p{k} = p{} + p{}*s\n", k - 1, k - 2));
    }
    check("recurrence.bg", &text, 0, "0 error(s)");
}

/// A transformer ratio or gyrator modulus must be a constant, also through a parameter.
#[test]
fn a_section_ratio_through_a_parameter_of_s_is_refused() {
    let file = write_temp(
        "tf_of_s.bg",
        "cauer 1\nparam r = 2*s\nchain c {\n  series 1\n  tf r\n}\nderive tmatrix of c\n",
    );
    let r = expect(&["check", file.to_str().unwrap()], 1, "E056");
    assert!(r.stderr.contains("tf_of_s.bg:5:6"), "{}", r.stderr);
    assert!(r.stderr.contains("depends on `s`"), "{}", r.stderr);
}
