//! The report a run hands to a colleague: `report.md` (snapshot), `report.html` (self-contained,
//! checked in a headless browser when one is installed), and the data files behind every figure.

use cauer::model::{self, RunOptions, RunReport, StepOutcome, StepResult};
use std::process::Command;

fn run_example(name: &str) -> RunReport {
    let path = format!("examples/{name}.bg");
    let source = std::fs::read_to_string(&path).unwrap();
    let loaded = model::load(&path, &source).unwrap_or_else(|e| panic!("{e}"));
    model::run(&loaded, &RunOptions { figures: true })
}

#[test]
fn report_md_of_the_flagship() {
    let r = run_example("submarine_actuator");
    assert!(r.succeeded());
    let md = model::render_markdown(&r);
    // It opens with the summary: one row a step.
    let summary = md.find("## Summary of results").unwrap();
    assert!(summary < md.find("## Step 1").unwrap());
    for s in &r.steps {
        assert!(md.contains(&format!("| {} | `{}` |", s.step, s.statement)));
    }
    // Every figure is embedded, with the CSV of its numbers beside it.
    for f in r.files.iter().filter(|f| f.name.ends_with(".svg")) {
        assert!(
            md.contains(&format!("]({})", f.name)),
            "{} not embedded",
            f.name
        );
    }
    for f in r.files.iter().filter(|f| f.name.ends_with(".csv")) {
        assert!(
            md.contains(&format!("[{0}]({0})", f.name)),
            "{} not linked",
            f.name
        );
    }
    // The 24-row C matrix of the state equations is compact: its pattern, then the nonzeros.
    assert!(md.contains("C (24 x 4, 23 nonzero)"), "{md}");
    // The errata stay.
    assert!(md.contains("## Where the report is inconsistent"));
    insta::assert_snapshot!("report_md_submarine_actuator", md);
}

#[test]
fn report_md_of_a_small_model() {
    let r = run_example("suspension_strut");
    insta::assert_snapshot!("report_md_suspension_strut", model::render_markdown(&r));
}

#[test]
fn every_figure_has_a_csv_with_units_in_its_header_and_results_json_names_it() {
    for name in [
        "submarine_actuator",
        "suspension_strut",
        "butterworth_filter",
        "brune_biquadratic",
        "elliptic_filter",
        "vibration_isolator",
    ] {
        let r = run_example(name);
        let json = serde_json::to_value(&r).unwrap();
        for (k, s) in r.steps.iter().enumerate() {
            let listed: Vec<&str> = json["steps"][k]["files"]
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_str().unwrap())
                .collect();
            assert_eq!(listed, s.files, "{name} step {}", s.step);
            for svg in s.files.iter().filter(|f| f.ends_with(".svg")) {
                // Schematics and bond-graph drawings are no plots of numbers.
                let is_schematic = matches!(
                    s.result(),
                    Some(
                        StepResult::Realization(_)
                            | StepResult::TwoPort(_)
                            | StepResult::Causality(_)
                    )
                );
                let csv = svg.replace(".svg", ".csv");
                if is_schematic {
                    continue;
                }
                assert!(s.files.contains(&csv), "{name}: {svg} has no CSV");
                let data = &r.files.iter().find(|f| f.name == csv).unwrap().contents;
                let header = data.lines().next().unwrap();
                for column in header.split(',') {
                    assert!(
                        column.ends_with(')') && column.contains(" ("),
                        "{name}: {csv}: column `{column}` has no unit"
                    );
                    assert!(!column.ends_with("(1)"), "{name}: {csv}: `{column}`");
                }
            }
            // Every realized network has its netlist.
            if let Some(StepResult::Realization(n)) = s.result() {
                assert!(
                    s.files.contains(&format!("{}.cir", n.result)),
                    "{name}: {} has no netlist",
                    n.result
                );
            }
        }
    }
}

#[test]
fn no_figure_axis_of_the_examples_is_labelled_one() {
    for name in [
        "submarine_actuator",
        "suspension_strut",
        "butterworth_filter",
        "brune_biquadratic",
        "elliptic_filter",
        "vibration_isolator",
    ] {
        let r = run_example(name);
        for f in r.files.iter().filter(|f| f.name.ends_with(".svg")) {
            assert!(
                !f.contents.contains("(1)</text>"),
                "{name}: {} has an axis labelled (1)",
                f.name
            );
        }
    }
}

fn chromium() -> Option<&'static str> {
    ["chromium", "chromium-browser", "google-chrome"]
        .into_iter()
        .find(|c| {
            Command::new(c)
                .arg("--version")
                .output()
                .map(|o| o.status.success())
                .unwrap_or(false)
        })
}

#[test]
fn report_html_is_self_contained_and_renders_in_a_headless_browser() {
    let r = run_example("submarine_actuator");
    let html = model::render_html(&r, &r.files);
    assert!(html.starts_with("<!DOCTYPE html>"));
    // Every SVG inline (as a data URI), no external style sheet or script.
    let svgs = r.files.iter().filter(|f| f.name.ends_with(".svg")).count();
    assert_eq!(
        html.matches("src=\"data:image/svg+xml;base64,").count(),
        svgs
    );
    assert!(!html.contains("<link") && !html.contains("<script"));
    let Some(browser) = chromium() else {
        eprintln!(
            "SKIPPED report_html_is_self_contained_and_renders_in_a_headless_browser (the browser part): chromium is not installed (apt-get install -y chromium)"
        );
        return;
    };
    let dir = std::env::temp_dir().join(format!("cauer-report-html-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let page = dir.join("report.html");
    std::fs::write(&page, &html).unwrap();
    // The DOM after layout: every image decoded with its natural size, and no error on the
    // console. A test copy of the page records, from before anything else runs, every
    // `console.error`, uncaught error and failed resource load (the `error` event in the
    // capture phase), and writes them with the images' state into the DOM, which
    // `--dump-dom` prints.
    let hook = "<script>window.__errors = []; const __ce = console.error; console.error = (...a) => { window.__errors.push('console: ' + a.join(' ')); __ce(...a); }; window.addEventListener('error', e => { window.__errors.push(e.message ? 'error: ' + e.message : 'failed to load: ' + ((e.target && (e.target.src || e.target.href)) || '?').slice(0, 80)); }, true);</script>";
    let script = "Array.from(document.images).map(i => i.complete && i.naturalWidth > 0).join(',')";
    let probe = dir.join("probe.html");
    let head = html.find("<head>").expect("report.html has a head") + "<head>".len();
    let hooked = format!("{}{hook}{}", &html[..head], &html[head..]);
    std::fs::write(
        &probe,
        hooked.replace(
            "</body>",
            &format!("<pre id=\"probe\"></pre><script>window.onload = () => {{ document.getElementById('probe').textContent = 'IMAGES:' + {script} + ' ERRORS:' + window.__errors.length + ':' + window.__errors.join(' | ') + ' END'; }};</script></body>"),
        ),
    )
    .unwrap();
    let out = Command::new(browser)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--virtual-time-budget=5000",
            "--dump-dom",
        ])
        .arg(format!("file://{}", probe.display()))
        .output()
        .unwrap();
    let dom = String::from_utf8_lossy(&out.stdout);
    let images = dom
        .split("IMAGES:")
        .nth(1)
        .and_then(|t| t.split('<').next())
        .unwrap_or_else(|| {
            panic!(
                "no probe output from {browser}:\n{}",
                String::from_utf8_lossy(&out.stderr)
            )
        });
    let (images, errors) = images
        .split_once(" ERRORS:")
        .expect("the probe's error list");
    let errors = errors.split(" END").next().unwrap_or(errors);
    assert!(
        errors.starts_with("0:"),
        "console errors or failed loads in report.html: {errors}"
    );
    let flags: Vec<&str> = images.trim().split(',').collect();
    assert_eq!(flags.len(), svgs, "{images}");
    assert!(
        flags.iter().all(|f| *f == "true"),
        "an image did not decode: {images}"
    );
    // A screenshot, for people to look at.
    let png = dir.join("report.png");
    let shot = Command::new(browser)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--hide-scrollbars",
            "--window-size=1200,3000",
        ])
        .arg(format!("--screenshot={}", png.display()))
        .arg(format!("file://{}", page.display()))
        .output()
        .unwrap();
    assert!(
        png.exists() && std::fs::metadata(&png).unwrap().len() > 10_000,
        "no screenshot: {}",
        String::from_utf8_lossy(&shot.stderr)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_failed_step_is_in_the_summary_and_the_list_of_steps_that_did_not_run() {
    let source =
        "cauer 1\nparam Z = (s - 1)/(s + 2)\nrealize Z form foster1 as N\ncheck passivity Z\n";
    let loaded = model::load("t.bg", source).unwrap();
    let r = model::run(&loaded, &RunOptions { figures: true });
    assert!(matches!(r.steps[0].outcome, StepOutcome::Failed { .. }));
    let md = model::render_markdown(&r);
    assert!(
        md.contains("| 1 | `realize Z form foster1 as N` | **failed**"),
        "{md}"
    );
    assert!(md.contains("## Steps that did not run"));
    let html = model::render_html(&r, &r.files);
    assert!(html.contains("<strong>failed</strong>"));
}
