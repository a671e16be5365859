//! The library pipeline (`cauer::model`): the checker and the runner agree, a failed step keeps
//! the others, every JSON float round-trips, and the CLI writes what succeeded.

use cauer::lang::builtins::{self, Builtin, Scenario, StepOptionId};
use cauer::model::{self, RunOptions, StepOutcome, StepResult};
use serde_json::Value;
use std::path::Path;
use std::process::Command;

fn run_source(source: &str) -> model::RunReport {
    let loaded = model::load("test.bg", source).unwrap_or_else(|e| panic!("{e}"));
    model::run(&loaded, &RunOptions { figures: false })
}

/// A chain whose unknown shunt admittance is solved for the desired driving-point impedance
/// `desired` (a function of `s` written with the built-ins).
fn synthesis_model(desired: &str) -> String {
    format!(
        "cauer 1\nmodel t\nchain c domain electrical {{\n  series 1\n  shunt unknown Y\n}}\n\
         synthesize Y in c such that effort(port1)/flow(port1) = {desired}\n"
    )
}

#[test]
fn every_function_of_the_table_is_accepted_by_check_and_evaluated_by_run() {
    for f in builtins::FUNCTIONS {
        // Each function in a desired response that the solve can meet: 1 + (something positive).
        let desired = match f.id {
            // The signals are the response itself, on the left of `=`.
            Builtin::Flow | Builtin::Effort | Builtin::FlowOut => "1 + 1/s".to_string(),
            Builtin::Natural => "natural(c) + 1/s".to_string(),
            Builtin::BandReject => {
                "1 + bandreject(tau1 = 0.1, tau2 = 5, alpha = 6, n = 1)".to_string()
            }
            Builtin::Gain => "1 + gain(k = 2)/s".to_string(),
            Builtin::LeadLag => "1 + leadlag(tz = 1, tp = 2)".to_string(),
            // The filter prototypes are values of parameters, realized as two-port ladders.
            Builtin::Butterworth
            | Builtin::Chebyshev1
            | Builtin::Chebyshev2
            | Builtin::Elliptic
            | Builtin::Bessel => {
                let call = match f.id {
                    Builtin::Butterworth => "butterworth(n = 3, wc = 1)",
                    Builtin::Chebyshev1 => "chebyshev1(n = 3, ripple_db = 0.5, wc = 1)",
                    Builtin::Chebyshev2 => "chebyshev2(n = 3, stop_db = 40, wc = 1)",
                    Builtin::Elliptic => "elliptic(n = 3, ripple_db = 0.5, stop_db = 40, wc = 1)",
                    _ => "bessel(n = 3, wc = 1)",
                };
                let source = format!(
                    "cauer 1\nparam H = 0.5*{call}\nrealize H two_port source = 1 load = 1\n"
                );
                let check = model::check("t.bg", &source);
                assert_eq!(check.errors, 0, "{}: {:#?}", f.name, check.diagnostics);
                let report = run_source(&source);
                assert!(report.succeeded(), "{}: {:#?}", f.name, report.steps);
                continue;
            }
        };
        let source = synthesis_model(&desired);
        let check = model::check("t.bg", &source);
        assert_eq!(check.errors, 0, "{}: {:#?}", f.name, check.diagnostics);
        let report = run_source(&source);
        assert!(report.succeeded(), "{}: {:#?}", f.name, report.steps);
    }
}

#[test]
fn every_realize_option_and_scenario_of_the_table_runs() {
    for o in builtins::REALIZE_OPTIONS
        .iter()
        .chain(builtins::REDUCE_OPTIONS)
        .chain(builtins::TWO_PORT_OPTIONS)
    {
        let step = match o.id {
            StepOptionId::Kt => "realize Z domain electrical kt = 2 as N",
            StepOptionId::Grounded => {
                "realize Z form foster1 domain translational grounded = 1 as N"
            }
            StepOptionId::Analogy => {
                "realize Z form foster1 domain electrical analogy = force_current as N"
            }
            StepOptionId::StablePart => "reduce Z to order 1 stable_part = 1 as N",
            StepOptionId::Prefer => "realize Z form minimal prefer = spread as N",
            StepOptionId::Source | StepOptionId::Load => {
                "realize H two_port source = 1 load = 1 as N"
            }
            StepOptionId::Reflection => {
                "realize H two_port source = 1 load = 1 reflection = right as N"
            }
            StepOptionId::First => "realize H two_port source = 1 load = 1 first = auto as N",
        };
        // The minimal search gets a biquadratic of three elements (R + (L || C)).
        let z = if o.id == StepOptionId::Prefer {
            "(s^2 + s + 1)/(s^2 + 1)"
        } else {
            "3 + 1/s + 1/(s+1) + 1/(s+9)"
        };
        let source =
            format!("cauer 1\nparam Z = {z}\nparam H = 0.5*butterworth(n = 3, wc = 1)\n{step}\n");
        assert_eq!(model::check("t.bg", &source).errors, 0, "{}", o.name);
        let report = run_source(&source);
        assert!(report.succeeded(), "{}: {:#?}", o.name, report.steps);
    }
    for sc in builtins::SCENARIOS {
        if sc.id == Scenario::SeaState {
            // A 600 s seaway simulation: covered by the flagship and the simulation tests.
            continue;
        }
        let source = format!("cauer 1\nsimulate {}\n", sc.name);
        assert_eq!(model::check("t.bg", &source).errors, 0, "{}", sc.name);
        assert!(run_source(&source).succeeded(), "{}", sc.name);
    }
}

#[test]
fn the_checker_refuses_what_the_runner_cannot_do() {
    for (source, code) in [
        ("cauer 1\nparam Z = 1 + 1/s\nrealize Z kx = 2\n", "E024"),
        ("cauer 1\nsimulate full-swep\n", "E020"),
        (
            "cauer 1\nparam Z = 1 + 1/s\nrealize Z analogy = force_curent\n",
            "E026",
        ),
        (
            "cauer 1\nparam Z = 1 + 1/s\nrealize Z form minimal prefer = inerter\n",
            "E026",
        ),
        (
            "cauer 1\nparam Z = 1 + 1/s\nrealize Z form ladder prefer = spread\n",
            "E056",
        ),
        (
            "cauer 1\nparam Z = 1 + 1/s\nreduce Z to order 1 stable = 1\n",
            "E024",
        ),
        (
            "cauer 1\nparam Z = 1 + 1/s\nreduce Z to order 1 stable_part = 2*s\n",
            "E051",
        ),
        (
            "cauer 1\nparam Z = 1 + 1/s\ncompare Z with report.eq99\n",
            "E020",
        ),
    ] {
        let check = model::check("t.bg", source);
        assert!(
            check
                .diagnostics
                .iter()
                .any(|d| d.code == code && d.is_error()),
            "{source}: {:#?}",
            check.diagnostics
        );
    }
}

/// The `.bg` files of the repository: the valid test data, the examples and every complete
/// model in the docs.
fn repository_models() -> Vec<(String, String)> {
    let mut out = Vec::new();
    // The examples with data of their own are in directories (`examples/fit_strut/`).
    let example_dirs = std::fs::read_dir("examples")
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_dir());
    let dirs: Vec<std::path::PathBuf> = ["tests/data/ok", "examples"]
        .iter()
        .map(std::path::PathBuf::from)
        .chain(example_dirs)
        .collect();
    for dir in dirs {
        let mut paths: Vec<_> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "bg"))
            .collect();
        paths.sort();
        for p in paths {
            out.push((
                p.display().to_string(),
                std::fs::read_to_string(&p).unwrap(),
            ));
        }
    }
    for doc in std::fs::read_dir("docs").unwrap() {
        let p = doc.unwrap().path();
        if p.extension().is_none_or(|e| e != "md") {
            continue;
        }
        let text = std::fs::read_to_string(&p).unwrap();
        let mut block: Option<String> = None;
        for (n, line) in text.lines().enumerate() {
            match (&mut block, line.trim_start().starts_with("```")) {
                (None, true) => block = Some(String::new()),
                (Some(b), true) => {
                    if b.trim_start().starts_with("cauer 1") {
                        out.push((format!("{}:{}", p.display(), n + 1), b.clone()));
                    }
                    block = None;
                }
                (Some(b), false) => {
                    b.push_str(line);
                    b.push('\n');
                }
                (None, false) => {}
            }
        }
    }
    out
}

#[test]
fn every_model_that_check_accepts_runs_or_fails_only_where_check_cannot_know() {
    let models = repository_models();
    assert!(models.len() >= 12, "{} models", models.len());
    let mut ran = 0;
    for (name, source) in &models {
        let check = model::check(name, source);
        if check.errors > 0 {
            continue;
        }
        let loaded = model::load(name, source).unwrap_or_else(|e| panic!("{name}: {e}"));
        // `fit` steps read their data relative to the model file (a docs block's is `docs/`).
        let dir = Path::new(name.split(':').next().unwrap_or(name))
            .parent()
            .unwrap_or(Path::new("."))
            .to_path_buf();
        let data = |path: &str| {
            std::fs::read_to_string(dir.join(path)).map_err(|e| {
                model::DataSourceError::Unreadable {
                    path: path.to_string(),
                    reason: e.to_string(),
                }
            })
        };
        let report = model::run_with(&loaded, &RunOptions { figures: false }, &data);
        if source.contains("\nfit ") {
            // A fit in the repository has its data: it runs.
            assert!(
                report.succeeded(),
                "{name}: {}",
                model::render_text(&report)
            );
        }
        for step in &report.steps {
            match &step.outcome {
                StepOutcome::Done { .. } | StepOutcome::Skipped { .. } => {}
                StepOutcome::Failed {
                    diagnostic,
                    checkable,
                } => {
                    assert!(
                        !checkable,
                        "{name}: check accepted what run refuses:\n{}",
                        diagnostic.rendered
                    );
                    // Located at the step (its line, or a part of it).
                    assert!(diagnostic.line >= step.line, "{name}: {diagnostic:?}");
                    assert!(
                        diagnostic
                            .rendered
                            .contains(&format!("{name}:{}:", diagnostic.line)),
                        "{}",
                        diagnostic.rendered
                    );
                }
            }
        }
        ran += 1;
    }
    assert!(ran >= 10, "only {ran} models ran");
}

#[test]
fn a_failed_step_keeps_the_others_and_skips_its_dependents() {
    // Step 2 fails (Z is not positive real, so no network); step 3 depends on its result and is
    // skipped; steps 1 and 4 run.
    let source = "cauer 1\nparam Z = (s - 1)/(s + 2)\nexpand Z\nrealize Z form foster1 as N\n\
                  compare N with report.eq54\ncheck passivity Z\n";
    let report = run_source(source);
    let status: Vec<&str> = report
        .steps
        .iter()
        .map(|s| match s.outcome {
            StepOutcome::Done { .. } => "done",
            StepOutcome::Failed { .. } => "failed",
            StepOutcome::Skipped { .. } => "skipped",
        })
        .collect();
    assert_eq!(status, ["done", "failed", "skipped", "done"]);
    let StepOutcome::Failed {
        diagnostic,
        checkable,
    } = &report.steps[1].outcome
    else {
        unreachable!()
    };
    assert!(!checkable);
    assert_eq!(diagnostic.line, 4);
    assert!(
        diagnostic.rendered.contains("test.bg:4:"),
        "{}",
        diagnostic.rendered
    );
    let StepOutcome::Skipped { depends_on, .. } = &report.steps[2].outcome else {
        unreachable!()
    };
    assert_eq!(*depends_on, 2);
    assert!(matches!(
        report.steps[3].result(),
        Some(StepResult::Passivity(p)) if !p.positive_real
    ));
}

/// Checks every pair of an `f64` and its exact rational in a JSON document: the float is the
/// `f64` nearest the exact value (so it was serialized at full precision). Returns how many.
fn check_exact_pairs(v: &Value, path: &str) -> usize {
    let exact_f64 = |t: &str| -> f64 {
        let r: cauer::number::Rational = t.parse().unwrap_or_else(|_| panic!("{path}: {t}"));
        cauer::number::rational_to_f64(&r)
    };
    let mut n = 0;
    match v {
        Value::Object(o) => {
            for (float_key, exact_key) in [("num", "num_exact"), ("den", "den_exact")] {
                if let (Some(Value::Array(f)), Some(Value::Array(e))) =
                    (o.get(float_key), o.get(exact_key))
                {
                    assert_eq!(f.len(), e.len(), "{path}");
                    for (f, e) in f.iter().zip(e) {
                        assert_eq!(
                            f.as_f64().unwrap(),
                            exact_f64(e.as_str().unwrap()),
                            "{path}"
                        );
                        n += 1;
                    }
                }
            }
            if let (Some(Value::Number(f)), Some(Value::String(e))) =
                (o.get("value"), o.get("exact"))
            {
                assert_eq!(f.as_f64().unwrap(), exact_f64(e), "{path}.value");
                n += 1;
            }
            for (k, x) in o {
                n += check_exact_pairs(x, &format!("{path}.{k}"));
            }
        }
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                n += check_exact_pairs(x, &format!("{path}[{i}]"));
            }
        }
        _ => {}
    }
    n
}

fn cauer(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_cauer"))
        .args(args)
        .output()
        .expect("cauer runs")
}

#[test]
fn every_json_float_is_the_nearest_f64_of_its_exact_value() {
    let mut documents: Vec<(String, Value)> = Vec::new();
    for args in [
        &[
            "realize",
            "(s^2+1)*(s^2+3)/(s*(s^2+2))",
            "--form",
            "foster1",
            "--json",
        ][..],
        &[
            "realize",
            "(s^2+1)*(s^2+3)/(s*(s^2+2))",
            "--form",
            "cauer2",
            "--json",
        ][..],
        &["tf", "(s+1/3)/(s^2+2/7*s+5)", "--json"][..],
        &["pfe", "(s+1/3)/((s+1)*(s+2/3))", "--json"][..],
        &["passivity", "(s^2+s/3+1)/(s+2/7)", "--json"][..],
        &["run", "examples/submarine_actuator.bg", "--json", "--quiet"][..],
        &["run", "examples/suspension_strut.bg", "--json", "--quiet"][..],
    ] {
        let out = cauer(args);
        assert!(
            out.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        documents.push((args.join(" "), serde_json::from_slice(&out.stdout).unwrap()));
    }
    let mut total = 0;
    for (name, doc) in &documents {
        let n = check_exact_pairs(doc, name);
        assert!(n > 0, "{name} has no exact pair");
        total += n;
    }
    assert!(total > 100, "{total}");
    // The value of the issue: 2/3 exactly is 0.6666666666666666, not 0.666667.
    let foster = &documents[0].1;
    let c = foster["elements"]
        .as_array()
        .unwrap()
        .iter()
        .find(|e| e["exact"] == "2/3")
        .expect("an element of 2/3");
    assert_eq!(c["value"].as_f64().unwrap(), 2.0 / 3.0);
}

#[test]
fn run_with_a_failed_step_writes_what_succeeded_and_exits_non_zero() {
    let dir = std::env::temp_dir().join(format!("cauer-pipeline-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let model = dir.join("m.bg");
    std::fs::write(
        &model,
        "cauer 1\nparam Z = (s - 1)/(s + 2)\nplot bode Z\nrealize Z form foster1 as N\ncheck passivity Z\n",
    )
    .unwrap();
    let out_dir = dir.join("out");
    let out = cauer(&[
        "run",
        model.to_str().unwrap(),
        "--out",
        out_dir.to_str().unwrap(),
        "--quiet",
    ]);
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("1 of 3 step(s) did not run"), "{stderr}");
    let md = std::fs::read_to_string(out_dir.join("report.md")).unwrap();
    assert!(md.contains("## Step 2: failed"), "{md}");
    assert!(md.contains("m.bg:4:"), "{md}");
    assert!(md.contains("## Step 3: `Z` is NOT positive real"), "{md}");
    let json: Value =
        serde_json::from_str(&std::fs::read_to_string(out_dir.join("results.json")).unwrap())
            .unwrap();
    assert_eq!(json["steps"][1]["status"], "failed");
    assert_eq!(json["steps"][1]["diagnostic"]["line"], 4);
    assert!(out_dir.join("bode_Z.svg").exists());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[cfg(unix)]
#[test]
fn out_never_writes_through_a_link_that_leaves_the_folder() {
    let dir = std::env::temp_dir().join(format!("cauer-links-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let out_dir = dir.join("out");
    std::fs::create_dir_all(&out_dir).unwrap();
    let outside = dir.join("outside.txt");
    std::fs::write(&outside, "keep me").unwrap();
    std::os::unix::fs::symlink(&outside, out_dir.join("report.md")).unwrap();
    let model = dir.join("m.bg");
    std::fs::write(&model, "cauer 1\nparam Z = 1 + 1/s\ncheck passivity Z\n").unwrap();
    let out = cauer(&[
        "run",
        model.to_str().unwrap(),
        "--out",
        out_dir.to_str().unwrap(),
        "--quiet",
    ]);
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("not a regular file"), "{stderr}");
    assert_eq!(std::fs::read_to_string(&outside).unwrap(), "keep me");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_repository_refers_to_nothing_outside_it() {
    let mut offenders = Vec::new();
    let mut stack = vec![Path::new(".").to_path_buf()];
    while let Some(dir) = stack.pop() {
        for e in std::fs::read_dir(&dir).unwrap() {
            let p = e.unwrap().path();
            let name = p.file_name().unwrap().to_string_lossy().to_string();
            if p.is_dir() {
                if !matches!(name.as_str(), "target" | ".git" | ".ci") {
                    stack.push(p);
                }
                continue;
            }
            let Ok(text) = std::fs::read_to_string(&p) else {
                continue;
            };
            // Spelled in two pieces so that this file does not find itself.
            if text.contains(concat!("NOTES", ".md")) || text.contains(concat!("../", "shared")) {
                offenders.push(p.display().to_string());
            }
        }
    }
    assert!(offenders.is_empty(), "{offenders:?}");
}

#[test]
fn the_analogy_and_stable_part_options_change_the_result() {
    // force_current realizes Z_e = 1/Z: the series R + C of Z = 3 + 1/s becomes a parallel
    // G + L, so the network has a resistor of 1/3 ohm and an inductor of 1 H.
    let source = "cauer 1\nparam Z = 3 + 1/s\n\
                  realize Z form foster1 domain electrical analogy = force_current as N\n";
    let report = run_source(source);
    assert!(report.succeeded(), "{:#?}", report.steps);
    let json = serde_json::to_string(&report).unwrap();
    assert!(
        json.contains("force-current") || json.contains("1/Z"),
        "{json}"
    );
    // Without stable_part the pole at the origin is an error that names the option.
    let source = "cauer 1\nparam Z = 1/s + 1/(s+1) + 1/(s+10)\nreduce Z to order 1 as R\n";
    let report = run_source(source);
    assert!(!report.succeeded());
    assert!(
        serde_json::to_string(&report)
            .unwrap()
            .contains("`stable_part = 1`"),
        "{:#?}",
        report.steps
    );
    let source =
        "cauer 1\nparam Z = 1/s + 1/(s+1) + 1/(s+10)\nreduce Z to order 1 stable_part = 1 as R\n";
    let report = run_source(source);
    assert!(report.succeeded(), "{:#?}", report.steps);
    let json = serde_json::to_value(&report).unwrap();
    let step = &json["steps"][0]["result"];
    assert_eq!(step["kept_states"], 1, "{step:#}");
    assert_eq!(step["den"].as_array().unwrap().len(), 3, "{step:#}");
}

/// `reduce state of GRAPH`: the checker wants a bond graph, the runner reduces the two-port's
/// state equations (two inputs, two outputs) and reports the reduced matrices, the bound, the
/// measured error and the passivity verdict.
#[test]
fn reduce_state_of_a_bond_graph_reduces_its_port_state_equations() {
    let graph = "cauer 1
bondgraph lad domain electrical {
  Se V1 ; 1 a ; R R1 = 1 ; I L1 = 1 ; 0 b ; C C1 = 1 ; 1 c ; R R2 = 2 ; I L2 = 1/2
  0 d ; C C2 = 2 ; 1 e ; I L3 = 1 ; R R3 = 1 ; Se V2
  bond V1 -> a ; bond a -> R1 ; bond a -> L1 ; bond a -> b ; bond b -> C1 ; bond b -> c
  bond c -> R2 ; bond c -> L2 ; bond c -> d ; bond d -> C2 ; bond d -> e ; bond e -> L3
  bond e -> R3 ; bond e -> V2
}
chain ch domain electrical {
  series 1
}
param Z = 1 + 1/s
";
    let source = format!("{graph}derive state of lad\nreduce state of lad to order 2 as Lr\n");
    let check = model::check("t.bg", &source);
    assert!(
        check.diagnostics.iter().all(|d| !d.is_error()),
        "{:#?}",
        check.diagnostics
    );
    let report = run_source(&source);
    assert!(report.succeeded(), "{:#?}", report.steps);
    let json = serde_json::to_value(&report).unwrap();
    let step = &json["steps"][1]["result"];
    assert_eq!(step["kind"], "state_reduction", "{step:#}");
    assert_eq!(step["inputs"], serde_json::json!(["V1", "V2"]), "{step:#}");
    assert_eq!(step["hsv"].as_array().unwrap().len(), 5, "{step:#}");
    assert_eq!(step["A"].as_array().unwrap().len(), 2, "{step:#}");
    assert_eq!(step["D"].as_array().unwrap().len(), 2, "{step:#}");
    let measured = step["hinf_error"]["value"].as_f64().unwrap();
    let bound = step["error_bound"].as_f64().unwrap();
    assert!(
        measured > 0.0 && measured <= bound * (1.0 + 1e-9),
        "{step:#}"
    );
    assert!(step["hinf_error"]["upper"].as_f64().unwrap() >= measured);
    assert!(step["passivity"]["positive_real"].is_boolean(), "{step:#}");
    let text = model::render_text(&report);
    assert!(text.contains("A_Lr (2 x 2)"), "{text}");
    // Each of the four entries has its own error, relative to its own peak; none exceeds the
    // whole matrix's error.
    let entries = step["entry_errors"].as_array().unwrap();
    assert_eq!(entries.len(), 4, "{step:#}");
    for e in entries {
        let err = e["error"].as_f64().unwrap();
        assert!(err <= measured * (1.0 + 1e-6), "{e:#}");
        let reference = e["reference"].as_f64().unwrap();
        assert!(
            (e["relative"].as_f64().unwrap() - err / reference).abs() < 1e-12,
            "{e:#}"
        );
    }
    assert!(text.contains("error by entry"), "{text}");
    assert!(text.contains("V2 / V1") || text.contains("/ V1:"), "{text}");
    // The target of `reduce state of` is a bond graph: a chain or a function is refused.
    for target in ["ch", "Z", "nothing"] {
        let source = format!("{graph}reduce state of {target} to order 1\n");
        let check = model::check("t.bg", &source);
        assert!(
            check
                .diagnostics
                .iter()
                .any(|d| d.is_error() && d.message.contains("bond graph")),
            "{target}: {:#?}",
            check.diagnostics
        );
    }
}

/// `reduce state of GRAPH ... as NAME` of a one-input graph binds `NAME` to the reduced
/// model's transfer function (here the admittance the source sees), which `plot bode` and
/// `check passivity` take; the reduced model of a two-input graph is refused as a function by
/// the checker, with the number of inputs.
#[test]
fn a_one_input_state_reduction_is_a_function_for_later_steps() {
    let graph = "cauer 1
bondgraph lad domain electrical {
  Se V1 ; 1 a ; R R1 = 1 ; I L1 = 1 ; 0 b ; C C1 = 1 ; 1 c ; R R2 = 2 ; I L2 = 1/2
  0 d ; C C2 = 2 ; 1 e ; I L3 = 1 ; R R3 = 1
  bond V1 -> a ; bond a -> R1 ; bond a -> L1 ; bond a -> b ; bond b -> C1 ; bond b -> c
  bond c -> R2 ; bond c -> L2 ; bond c -> d ; bond d -> C2 ; bond d -> e ; bond e -> L3
  bond e -> R3
}
";
    let source = format!(
        "{graph}reduce state of lad to order 2 as Yr\nplot bode Yr\ncheck passivity Yr\nexpand Yr\n"
    );
    let check = model::check("t.bg", &source);
    assert_eq!(check.errors, 0, "{:#?}", check.diagnostics);
    let report = run_source(&source);
    assert!(report.succeeded(), "{:#?}", report.steps);
    let json = serde_json::to_value(&report).unwrap();
    let step = &json["steps"][0]["result"];
    assert_eq!(step["kind"], "state_reduction", "{step:#}");
    // The bound function is the transfer function of the reduced A, B, C, D.
    let f = report.function("Yr").expect("Yr is bound");
    let den = step["function"]["den"].as_array().unwrap();
    assert_eq!(den.len(), 3, "{step:#}");
    let a = &step["A"];
    let get = |m: &Value, i: usize, j: usize| m[i][j].as_f64().unwrap();
    for w in [0.1, 1.0, 7.0] {
        let s = num_complex::Complex64::new(0.0, w);
        // C (sI - A)^{-1} B + D for the 2x2 reduced model, by Cramer's rule.
        let (a11, a12, a21, a22) = (get(a, 0, 0), get(a, 0, 1), get(a, 1, 0), get(a, 1, 1));
        let det = (s - a11) * (s - a22) - a12 * a21;
        let (b1, b2) = (get(&step["B"], 0, 0), get(&step["B"], 1, 0));
        let x1 = ((s - a22) * b1 + a12 * b2) / det;
        let x2 = (a21 * b1 + (s - a11) * b2) / det;
        let g = get(&step["C"], 0, 0) * x1 + get(&step["C"], 0, 1) * x2 + get(&step["D"], 0, 0);
        let fv = f.map_f64().eval_complex(s);
        assert!((fv - g).norm() < 1e-9 * g.norm(), "w {w}: {fv} vs {g}");
    }
    // The passive ladder's reduced admittance is positive real, and `check passivity` says so.
    assert_eq!(step["passivity"]["positive_real"], true, "{step:#}");
    assert!(matches!(report.steps[2].outcome, StepOutcome::Done { .. }));
    // A two-input graph: the reduced model is no function, and the checker says why.
    let two = graph
        .replace("R R3 = 1\n", "R R3 = 1 ; Se V2\n")
        .replace("bond e -> R3\n", "bond e -> R3 ; bond e -> V2\n");
    let source = format!("{two}reduce state of lad to order 2 as Lr\nplot bode Lr\n");
    let check = model::check("t.bg", &source);
    let e = check
        .diagnostics
        .iter()
        .find(|d| d.is_error())
        .expect("an error");
    assert!(
        e.message
            .contains("`Lr` is the reduced state model of `lad`, which has 2 inputs"),
        "{:#?}",
        check.diagnostics
    );
}

#[test]
fn every_plot_option_of_the_table_is_accepted_by_check_and_applied_by_run() {
    use builtins::PlotOption;
    for o in builtins::PLOT_OPTIONS {
        for kind in o.kinds {
            let clause = match (o.id, *kind) {
                (PlotOption::From, _) => "from 0.1 to 100".to_string(),
                (PlotOption::To, "step") => "to 3".to_string(),
                (PlotOption::To, _) => "from 0.5 to 50".to_string(),
                (PlotOption::Points, _) => "points 37".to_string(),
            };
            let source = format!("cauer 1\nparam Z = 1/(s + 1)\nplot {kind} Z {clause}\n");
            let check = model::check("t.bg", &source);
            assert_eq!(check.errors, 0, "{source}: {:#?}", check.diagnostics);
            let loaded = model::load("t.bg", &source).unwrap();
            let report = model::run(&loaded, &RunOptions { figures: true });
            assert!(report.succeeded(), "{source}: {:#?}", report.steps);
            let csv = report
                .files
                .iter()
                .find(|f| f.name.ends_with(".csv"))
                .unwrap();
            let rows: Vec<Vec<f64>> = csv
                .contents
                .lines()
                .skip(1)
                .map(|l| l.split(',').filter_map(|c| c.parse().ok()).collect())
                .collect();
            // The Nyquist CSV holds omega, then Re Z(jw): 1/(1 + w^2) at the ends of the sweep.
            let col = usize::from(*kind == "nyquist");
            let first = rows.first().unwrap()[col];
            let last = rows.last().unwrap()[col];
            match (o.id, *kind) {
                (PlotOption::From, "nyquist") => assert!(
                    (first - 1.0 / 1.01).abs() < 1e-12 && (last - 1.0 / 10001.0).abs() < 1e-12,
                    "{source}"
                ),
                (PlotOption::To, "nyquist") => {
                    assert!((last - 1.0 / 2501.0).abs() < 1e-12, "{source}")
                }
                (PlotOption::From, _) => assert!(
                    (first - 0.1).abs() < 1e-12 && (last - 100.0).abs() < 1e-9,
                    "{source}"
                ),
                (PlotOption::To, "step") => assert!((last - 3.0).abs() < 1e-9, "{source}: {last}"),
                (PlotOption::To, _) => assert!((last - 50.0).abs() < 1e-9, "{source}"),
                (PlotOption::Points, "bode") => assert_eq!(rows.len(), 37, "{source}"),
                (PlotOption::Points, _) => assert!(rows.len() >= 37, "{source}"),
            }
        }
    }
    // Options that do not apply, or are out of range, are E032 in the checker.
    for bad in [
        "plot poles Z from 1 to 10",
        "plot bode Z from 10 to 1",
        "plot bode Z from 1e-2",
        "plot bode Z points 1",
        "plot step Z from 1 to 2",
        "plot bode Z points 10 points 20",
    ] {
        let source = format!("cauer 1\nparam Z = 1/(s + 1)\n{bad}\n");
        let check = model::check("t.bg", &source);
        assert!(
            check.diagnostics.iter().any(|d| d.code == "E032"),
            "{bad}: {:#?}",
            check.diagnostics
        );
    }
}

#[test]
fn derive_causality_and_plot_bondgraph_print_the_assignment_and_draw_it() {
    let source = std::fs::read_to_string("examples/submarine_actuator.bg").unwrap();
    let source = format!("{source}\nderive causality of shaft\nplot bondgraph surface\n");
    let loaded = model::load("t.bg", &source).unwrap();
    let report = model::run(&loaded, &RunOptions { figures: true });
    let n = report.steps.len();
    for (step, stem) in [(n - 2, "causality_shaft"), (n - 1, "bondgraph_surface")] {
        let s = &report.steps[step];
        let Some(StepResult::Causality(a)) = s.result() else {
            panic!("{:#?}", s.outcome)
        };
        assert!(!a.bonds.is_empty());
        let StepOutcome::Done { text, .. } = &s.outcome else {
            unreachable!()
        };
        assert!(text.contains("integral"), "{text}");
        assert_eq!(s.files, vec![format!("{stem}.svg"), format!("{stem}.tex")]);
    }
    let check = model::check(
        "t.bg",
        "cauer 1\nchain c {\n  series 1\n}\nplot bondgraph c\n",
    );
    assert!(check.diagnostics.iter().any(|d| d.code == "E030"));
}

/// `z11 of CHAIN` is a function wherever a step takes one: the input impedance of a ladder,
/// realized, equals the same continued fraction typed by hand; an entry of a chain with an
/// unknown, an entry name that no form has and a chain that does not exist are errors of check.
#[test]
fn entries_of_a_chain_are_functions_of_the_steps() {
    let chain = "cauer 1\nchain ladder domain electrical {\n  series 1*s\n  shunt 2*s\n  \
                 series 1*s\n  shunt 1\n}\n";
    let by_entry = run_source(&format!(
        "{chain}check passivity z11 of ladder\nrealize z11 of ladder form cauer1 as N\n\
         expand y22 of ladder\nreduce z22 of ladder to order 1\n"
    ));
    assert!(by_entry.succeeded(), "{:#?}", by_entry.steps);
    let by_hand =
        run_source("cauer 1\nparam Z = s + 1/(2*s + 1/(s + 1))\nrealize Z form cauer1 as N\n");
    assert!(by_hand.succeeded(), "{:#?}", by_hand.steps);
    let network = |r: &model::RunReport, k: usize| {
        let v = serde_json::to_value(r).unwrap();
        v["steps"][k]["result"].clone()
    };
    let (a, b) = (network(&by_entry, 1), network(&by_hand, 0));
    assert!(a["elements"].is_array(), "{a:#}");
    assert_eq!(a["elements"], b["elements"], "{a:#}\n{b:#}");
    // The default names of results and files carry no spaces.
    let report = run_source(&format!("{chain}realize z11 of ladder form cauer1\n"));
    let v = serde_json::to_value(&report).unwrap();
    assert_eq!(v["steps"][0]["result"]["result"], "z11_of_ladder_network");

    let codes = |src: &str| -> Vec<String> {
        model::check("t.bg", src)
            .diagnostics
            .iter()
            .map(|d| d.code.clone())
            .collect()
    };
    let unknown = "cauer 1\nchain c domain translational {\n  series unknown Zs\n  shunt 2*s\n}\n";
    assert_eq!(codes(&format!("{unknown}realize z11 of c\n")), ["E030"]);
    assert_eq!(codes(&format!("{chain}expand z13 of ladder\n")), ["E056"]);
    assert_eq!(codes(&format!("{chain}plot bode z11 of nope\n")), ["E022"]);
}

#[test]
fn a_limit_in_the_desired_response_is_taken_of_the_whole_expression() {
    // With `param K -> inf`, `(K*s + 1)/(K + 1)` tends to `s` (leading terms in K); K alone
    // diverges, so a term-by-term limit refused it.
    let source = "cauer 1\nmodel t\nparam K -> inf\nchain c domain electrical {\n  series 1\n  shunt unknown Y\n}\n\
         synthesize Y in c such that effort(port1)/flow(port1) = 1 + (K*s + 1)/(K + 1)\n";
    let check = model::check("t.bg", source);
    assert_eq!(check.errors, 0, "{:#?}", check.diagnostics);
    let report = run_source(source);
    assert!(report.succeeded(), "{:#?}", report.steps);
    let text = format!("{:?}", report.steps);
    assert!(!text.contains("diverges"), "{text}");
}

#[test]
fn a_realized_network_is_a_function_of_the_later_steps() {
    // `cauer check` accepts the name of a realized network wherever a function goes (the
    // guarantee test found `plot bode Z X_foster2` failing at run time): its function is the
    // target's impedance, which the realization was verified against.
    let report = run_source(
        "cauer 1\nparam X = (s^2 + 1)*(s^2 + 3)/(s*(s^2 + 2))\n\
         realize X form foster2 domain electrical as Xf\nplot bode X Xf\n\
         check passivity Xf\nexpand Xf\n",
    );
    assert!(report.succeeded(), "{:#?}", report.steps);
    let x = report.function("X").expect("X is a function");
    assert_eq!(report.function("Xf"), Some(x));
}

#[test]
fn a_shunt_unknown_is_realized_as_the_element_it_is_the_admittance_of() {
    // The quarter car of docs/language.md: the strut is a `shunt` of the translational chain,
    // so the solved unknown is its admittance; `realize` makes the strut from 1/Ys, which is
    // the spring and damper the target transmissibility was made with (c = 1000, k = 15000).
    let report = run_source(
        "cauer 1\nparam ms = 250 kg\nparam mu = 35 kg\nparam kt = 150000 N/m\n\
         param k = 15000 N/m\nparam c = 1000 N*s/m\n\
         param T = (c*kt*s + k*kt)/(ms*mu*s^4 + c*(ms + mu)*s^3 + (k*(ms + mu) + kt*ms)*s^2 + c*kt*s + k*kt)\n\
         chain car domain translational {\n  shunt s/kt\n  series mu*s\n  shunt unknown Ys\n  series ms*s\n}\n\
         synthesize Ys in car such that flow_out(port2)/flow(port1) = T\n\
         realize Ys form foster1 domain translational as strut\n",
    );
    assert!(report.succeeded(), "{:#?}", report.steps);
    let strut = report.function("strut").expect("the strut is a function");
    let expected: cauer::poly::RationalFunction<cauer::number::Rational> =
        cauer::symbolic::eval_in_s(&cauer::lang::parse_expr("1000 + 15000/s").unwrap()).unwrap();
    assert_eq!(strut, expected);
    let text = model::render_text(&report);
    assert!(text.contains("`Ys` is an admittance"), "{text}");
}
