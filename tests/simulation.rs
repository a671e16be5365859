//! End-to-end tests of `cauer simulate`: the JSON documents, the files written by `--out`, the
//! comparison with the report's table 2, and errors on bad input.

use serde_json::Value;
use std::process::Command;

fn cauer(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_cauer"))
        .args(args)
        .output()
        .expect("cauer runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn json(args: &[&str]) -> Value {
    let (code, stdout, stderr) = cauer(args);
    assert_eq!(code, 0, "{stderr}");
    serde_json::from_str(&stdout).expect("one JSON document")
}

#[test]
fn full_sweep_json_holds_time_series_power_and_energy() {
    let doc = json(&[
        "simulate",
        "full-sweep",
        "--json",
        "--sample-interval",
        "0.5",
    ]);
    let peak = doc["peak_power_w"].as_f64().unwrap();
    let energy = doc["energy_j"].as_f64().unwrap();
    assert!(peak > 0.0 && energy > 0.0);
    assert!(energy >= doc["net_energy_j"].as_f64().unwrap());
    let ts = &doc["time_series"];
    let n = ts["t_s"].as_array().unwrap().len();
    assert_eq!(n, 117, "0 to 58 s every 0.5 s");
    for key in ["power_w", "torque_nm", "stern_rad", "pitch_rad", "energy_j"] {
        assert_eq!(ts[key].as_array().unwrap().len(), n, "{key}");
    }
    // Table 2 (full sweep: 130 kW, 493 kJ) next to ours, with the ratio.
    let t2 = doc["table2"].as_array().unwrap();
    assert_eq!(t2.len(), 2);
    assert_eq!(t2[0]["report"].as_f64().unwrap(), 130e3);
    assert_eq!(t2[1]["report"].as_f64().unwrap(), 493e3);
    let ratio = t2[1]["ratio"].as_f64().unwrap();
    assert!((ratio - energy / 493e3).abs() < 1e-12);
    // Section 4.1: the storage is five times the energy.
    assert!((doc["storage_requirement_j"].as_f64().unwrap() - 5.0 * energy).abs() < 1e-6);
}

/// Table 2 of the report against our runs, at three significant digits. The Hoerner lift of the
/// flagship planes is an order of magnitude below the report; the lift implied by table 4's
/// `Z_ds` comes within a factor of about 2.5 (see docs/simulation.md).
#[test]
fn table2_comparison_snapshot() {
    let mut lines = Vec::new();
    for lift in ["hoerner", "table4"] {
        for scenario in ["full-sweep", "emergency-surfacing"] {
            let doc = json(&[
                "simulate",
                scenario,
                "--json",
                "--hinge-lift",
                lift,
                "--sample-interval",
                "1",
            ]);
            for c in doc["table2"].as_array().unwrap() {
                lines.push(format!(
                    "{lift:8} {:32} report {:>9.3e} ours {:>9.3e} ratio {:.3}",
                    c["quantity"].as_str().unwrap(),
                    c["report"].as_f64().unwrap(),
                    c["ours"].as_f64().unwrap(),
                    c["ratio"].as_f64().unwrap()
                ));
            }
        }
    }
    insta::assert_snapshot!(lines.join("\n"));
}

#[test]
fn emergency_surfacing_reaches_the_surface() {
    let doc = json(&["simulate", "emergency-surfacing", "--json"]);
    let t = doc["surfaced_at_s"].as_f64().expect("surfaced");
    assert!(t > 10.0 && t < 400.0, "{t}");
    let depth = doc["time_series"]["depth_m"].as_array().unwrap();
    assert!(depth.last().unwrap().as_f64().unwrap().abs() < 1e-3);
}

#[test]
fn sea_state_reports_energy_per_design() {
    let doc = json(&[
        "simulate",
        "sea-state",
        "--json",
        "--duration",
        "150",
        "--components",
        "40",
    ]);
    let energy = doc["energy_j"].as_object().unwrap();
    assert_eq!(energy.len(), 4);
    assert_eq!(energy["passive"].as_f64().unwrap(), 0.0);
    let designs = doc["designs"].as_array().unwrap();
    let natural = designs[0]["rms_angle_rad"].as_f64().unwrap();
    let passive = designs[3]["rms_angle_rad"].as_f64().unwrap();
    assert!(passive < 0.5 * natural, "{passive} {natural}");
    assert!(designs[3]["passive_absorbed_j"].as_f64().unwrap() > 0.0);
}

#[test]
fn sea_state_takes_designs_as_coefficients() {
    // Zred of eq. 53 given explicitly reproduces the default run.
    let base = [
        "simulate",
        "sea-state",
        "--json",
        "--duration",
        "100",
        "--components",
        "30",
    ];
    let a = json(&base);
    let mut args = base.to_vec();
    args.extend(["--zred", "1.702e5,2.192e6,6.498e5/1,0.7527,0.4306"]);
    let b = json(&args);
    let key = "passive_absorbed_j";
    assert_eq!(a["designs"][3][key], b["designs"][3][key]);
    // A plain damper of 1e6 N m s/rad as (c).
    let mut args = base.to_vec();
    args.extend(["--zred", "1e6/1"]);
    let c = json(&args);
    assert!(c["designs"][3][key].as_f64().unwrap() > 0.0);
}

#[test]
fn out_writes_svg_plots() {
    let dir = std::env::temp_dir().join(format!("cauer-sim-test-{}", std::process::id()));
    let (code, stdout, stderr) = cauer(&["simulate", "full-sweep", "--out", dir.to_str().unwrap()]);
    assert_eq!(code, 0, "{stderr}");
    assert!(stdout.contains("full sweep peak power"), "{stdout}");
    // Every figure has its CSV (units in every header), and every file written is named.
    for name in ["full-sweep.csv", "full-sweep-ragone.csv"] {
        let csv = std::fs::read_to_string(dir.join(name)).unwrap();
        let header = csv.lines().next().unwrap();
        assert!(
            header.split(',').all(|c| c.ends_with(')')),
            "{name}: {header}"
        );
        assert!(
            stderr.contains(&format!("wrote {}", dir.join(name).display())),
            "{stderr}"
        );
    }
    for name in ["full-sweep.svg", "full-sweep-ragone.svg"] {
        let svg = std::fs::read_to_string(dir.join(name)).unwrap();
        assert!(
            svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"),
            "{name}"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    for args in [
        vec!["simulate", "full-sweep", "--speed=-1"],
        vec!["simulate", "emergency-surfacing", "--blow", "2"],
        vec!["simulate", "sea-state", "--beaufort", "13"],
        vec!["simulate", "sea-state", "--hs", "nan"],
        vec!["simulate", "sea-state", "--zred", "1,2,3"],
        vec!["simulate", "sea-state", "--zred", "1,2,3/1,x"],
        vec!["simulate", "sea-state", "--za", "1,2,3/1,1"],
    ] {
        let (code, stdout, stderr) = cauer(&args);
        assert_eq!(code, 1, "{args:?}: {stderr}");
        assert!(stdout.is_empty());
        assert!(stderr.starts_with("error:"), "{stderr}");
        assert!(!stderr.contains("panicked"), "{stderr}");
    }
    let (code, _, _) = cauer(&["simulate", "no-such-scenario"]);
    assert_eq!(code, 2);
}
