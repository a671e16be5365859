//! Integration tests of the `cauer` binary: exit codes, stdout JSON, stderr diagnostics.

use std::process::{Command, Output};

fn cauer(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cauer"))
        .args(args)
        .output()
        .expect("the cauer binary runs")
}

fn json(out: &Output) -> serde_json::Value {
    assert!(
        out.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("stdout is one JSON document")
}

#[test]
fn tf_normalizes_and_reports_in_json() {
    let out = cauer(&["tf", "(2*s^2 - 2)/(4*s + 4)", "--json", "--at", "1"]);
    let v = json(&out);
    assert_eq!(v["num_exact"], serde_json::json!(["1/2", "-1/2"]));
    assert_eq!(v["den_exact"], serde_json::json!(["1"]));
    assert_eq!(v["proper"], false);
    let value = &v["at"][0]["value"];
    assert_eq!(value[0].as_f64().unwrap(), -0.5);
    assert_eq!(value[1].as_f64().unwrap(), 0.5);
}

#[test]
fn tf_syntax_error_points_at_the_column() {
    let out = cauer(&["tf", "s^2 + * 3"]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("<EXPR>:1:7"), "{err}");
    assert!(out.stdout.is_empty());
}

#[test]
fn tf_unknown_name_is_an_error_not_a_panic() {
    let out = cauer(&["tf", "s + x"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("unknown name `x`"));
}

#[test]
fn twoport_l_section_in_z_form() {
    let out = cauer(&[
        "twoport",
        "series(2*s)",
        "shunt(1/(3*s))",
        "--form",
        "z",
        "--at",
        "1",
        "--json",
    ]);
    let v = json(&out);
    let m = &v["at"][0]["matrix"];
    assert_eq!(m[0][0][1].as_f64().unwrap(), 5.0);
    assert_eq!(m[0][1][1].as_f64().unwrap(), 3.0);
    assert_eq!(v["reciprocal"], true);
}

#[test]
fn twoport_series_element_has_no_z_matrix() {
    let out = cauer(&["twoport", "series(2*s)", "--form", "z"]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("Z matrix does not exist"), "{err}");
}

/// `--form s` and `--form t` of the L section `series(2s) shunt(1/(3s))` at w = 1 against
/// scikit-rf 1.x (`a2s(A, 50)`, `s2t`), and the exact S11 of a series resistor equal to z0.
#[test]
fn twoport_scattering_forms_match_scikit_rf() {
    let close = |v: &serde_json::Value, re: f64, im: f64| {
        let (a, b) = (v[0].as_f64().unwrap(), v[1].as_f64().unwrap());
        assert!(
            (a - re).abs() < 1e-8 && (b - im).abs() < 1e-8,
            "{v} vs {re} {im}"
        );
    };
    let l = [
        "twoport",
        "series(2*s)",
        "shunt(1/(3*s))",
        "--at",
        "1",
        "--json",
    ];
    let v = json(&cauer(&[&l[..], &["--form", "s"]].concat()));
    assert_eq!(v["z0"], serde_json::json!([50.0, 50.0]));
    let m = &v["at"][0]["matrix"];
    close(&m[0][0], -0.9733431, 0.19620579);
    close(&m[0][1], 0.01880867, 0.11727207);
    close(&m[1][1], -0.98588221, 0.11802441);
    let v = json(&cauer(&[&l[..], &["--form", "t"]].concat()));
    let m = &v["at"][0]["matrix"];
    close(&m[0][0], 1.33333333, 8.31333333);
    close(&m[0][1], 0.33333333, 8.35333333);
    close(&m[1][0], 0.33333333, -8.35333333);
    close(&m[1][1], 1.33333333, -8.31333333);
    // Unequal reference impedances (50 and 75 ohms).
    let v = json(&cauer(
        &[&l[..], &["--form", "s", "--z0", "50", "--z0", "75"]].concat(),
    ));
    let m = &v["at"][0]["matrix"];
    close(&m[0][0], -0.97559518, 0.19689836);
    close(&m[1][0], 0.01349578, 0.09624417);
    close(&m[1][1], -0.99212407, 0.07902381);
    // Exact in s: a series resistor of z0 has S11 = 1/3 and S21 = 2/3.
    let out = cauer(&["twoport", "series(50)", "--form", "s"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("S11 = 1/3") && text.contains("S21 = 2/3"),
        "{text}"
    );
    assert!(text.contains("50 ohms"), "{text}");
    // pytc2's normalized S: a series inductor s with z0 = 1 has S11 = s/(s + 2).
    let out = cauer(&["twoport", "series(s)", "--form", "s", "--z0", "1"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("S11 = (s)/(s + 2)"), "{text}");
}

/// `--matrix FORM ...`: a given (non-reciprocal) matrix converted exactly, against scikit-rf's
/// `z2a` and `z2s`; a form that does not exist names its condition.
#[test]
fn twoport_converts_a_given_matrix() {
    let v = json(&cauer(&[
        "twoport", "--matrix", "z", "1", "2", "3", "4", "--form", "abcd", "--json",
    ]));
    assert_eq!(v["entries"]["A"]["num_exact"], serde_json::json!(["1/3"]));
    assert_eq!(v["entries"]["B"]["num_exact"], serde_json::json!(["-2/3"]));
    assert_eq!(v["reciprocal"], false);
    let out = cauer(&[
        "twoport", "--matrix", "z", "1", "2", "3", "4", "--form", "s",
    ]);
    let text = String::from_utf8_lossy(&out.stdout);
    // S = (Z - 50)(Z + 50)^-1: S11 = -2652/2748, S12 = 200/2748, S21 = 300/2748.
    assert!(text.contains("S11 = -221/229"), "{text}");
    assert!(text.contains("S12 = 50/687"), "{text}");
    assert!(text.contains("S21 = 25/229"), "{text}");
    let out = cauer(&[
        "twoport", "--matrix", "z", "1", "2", "0", "4", "--form", "a",
    ]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("ABCD matrix does not exist") && err.contains("`z21`"),
        "{err}"
    );
    // The same matrix has a Y matrix, [[1, -1/2], [0, 1/4]], and it comes back to Z.
    let out = cauer(&[
        "twoport", "--matrix", "y", "1", "-1/2", "0", "1/4", "--form", "z",
    ]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("z12 = 2") && text.contains("z21 = 0"),
        "{text}"
    );
}

/// Element values as names: the entries in R1, C1.
#[test]
fn twoport_symbolic_element_values() {
    let out = cauer(&["twoport", "series(R1)", "shunt(C1*s)", "--form", "z"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // z11 = R1 + 1/(C1 s), z21 = 1/(C1 s).
    assert!(text.contains("z21 = 1/(C1*s)"), "{text}");
    assert!(
        text.contains("reciprocal: true, symmetric: false"),
        "{text}"
    );
    let v = json(&cauer(&[
        "twoport",
        "series(R1)",
        "--form",
        "s",
        "--z0",
        "1",
        "--json",
    ]));
    assert_eq!(v["symbolic"], true);
    let s11 = v["entries"]["S11"]["text"].as_str().unwrap();
    assert!(s11.contains("R1") && s11.contains("2"), "{s11}");
    let out = cauer(&["twoport", "series(R1)", "--at", "1"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("R1"));
}

/// Named reference impedances, as pytc2's `SparZ_s(Zexc, Z01, Z02)`: S11 =
/// (Zexc - Z01 + Z02)/(Z01 + Z02 + Zexc), S21 = 2 Z02 sqrt(Z01/Z02)/(Z01 + Z02 + Zexc).
#[test]
fn twoport_named_reference_impedances() {
    let out = cauer(&[
        "twoport",
        "series(Zexc)",
        "--form",
        "s",
        "--z0",
        "Z01",
        "--z0",
        "Z02",
    ]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(text.contains("sqrt(Z01/Z02)"), "{text}");
    let out = cauer(&[
        "twoport",
        "series(Zexc)",
        "--form",
        "s",
        "--z0",
        "Z0",
        "--json",
    ]);
    let v = json(&out);
    let s11 = v["entries"]["S11"]["text"].as_str().unwrap();
    assert!(s11.contains("Zexc") && s11.contains("Z0"), "{s11}");
    assert_eq!(v["z0_exact"], serde_json::json!(["Z0", "Z0"]));
    let out = cauer(&["twoport", "series(1)", "--form", "s", "--z0", "-5"]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("positive"));
}

/// A pole at one frequency is reported there; the other entries and frequencies keep values.
#[test]
fn twoport_pole_at_one_frequency_keeps_the_rest() {
    let v = json(&cauer(&[
        "twoport",
        "series(1/(s^2+1))",
        "--at",
        "1",
        "--at",
        "2",
        "--json",
    ]));
    let first = &v["at"][0];
    assert_eq!(first["entries"]["B"]["pole"], true);
    assert_eq!(first["pole"], true);
    assert_eq!(first["entries"]["A"]["value"][0].as_f64(), Some(1.0));
    let second = &v["at"][1];
    assert_eq!(second["pole"], false);
    assert!((second["entries"]["B"]["value"][0].as_f64().unwrap() + 1.0 / 3.0).abs() < 1e-15);
    let v = json(&cauer(&[
        "tf",
        "1/(s^2+1)",
        "--at",
        "1",
        "--at",
        "2",
        "--json",
    ]));
    assert_eq!(v["at"][0]["pole"], true);
    assert!((v["at"][1]["value"][0].as_f64().unwrap() + 1.0 / 3.0).abs() < 1e-15);
}

#[test]
fn usage_errors_exit_with_two() {
    let out = cauer(&["no-such-command"]);
    assert_eq!(out.status.code(), Some(2));
}

/// Writes a `.bg` file into the test's own temporary folder and returns its path.
fn bg_file(name: &str, text: &str) -> std::path::PathBuf {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("cli_plots");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn every_plot_kind_writes_an_svg() {
    let file = bg_file(
        "plots.bg",
        "cauer 1\nmodel plots \"plot kinds\"\n\
         param H = 1/(s^3 + 2*s^2 + 2*s + 1)\n\
         param Y = (s + 1)/(s^2 + 0.4*s + 1)\n\
         plot bode H\nplot nyquist Y H\nplot poles H Y\nplot step H Y\n",
    );
    let out_dir = file.with_file_name("plots_out");
    let _ = std::fs::remove_dir_all(&out_dir);
    let out = cauer(&[
        "run",
        file.to_str().unwrap(),
        "--out",
        out_dir.to_str().unwrap(),
        "--quiet",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for (name, title) in [
        ("bode_H.svg", "Bode plot of H"),
        ("nyquist_Y_H.svg", "Nyquist diagram of Y, H"),
        ("poles_H_Y.svg", "Poles and zeros of H, Y"),
        ("step_H_Y.svg", "Step response of H, Y"),
    ] {
        let svg = std::fs::read_to_string(out_dir.join(name)).expect(name);
        assert!(
            svg.starts_with("<svg") || svg.starts_with("<?xml"),
            "{name}"
        );
        assert!(svg.contains(title), "{name} lacks its title");
    }
}

#[test]
fn step_plot_of_an_improper_function_is_an_error_with_its_position() {
    let file = bg_file(
        "improper_step.bg",
        "cauer 1\nmodel p \"p\"\nparam Z = s + 1/s\nplot step Z\n",
    );
    let out = cauer(&["run", file.to_str().unwrap()]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("improper"), "{err}");
    assert!(err.contains("improper_step.bg:4:1"), "{err}");
}

#[test]
fn sea_state_is_a_step_of_a_run() {
    let file = bg_file(
        "sea.bg",
        "cauer 1\nmodel sea \"sea state\"\nsimulate sea-state\n",
    );
    let out = cauer(&["run", file.to_str().unwrap(), "--json"]);
    let v = json(&out);
    let result = &v["steps"][0]["result"];
    // Without Za and Zred in the run, the step uses the reconstructed Za and eq. 53; the
    // passive design draws nothing from a supply, and it reduces the surface motion.
    assert_eq!(result["sources"]["passive"], "eq. 53");
    assert_eq!(result["energy_j"]["passive"].as_f64(), Some(0.0));
    assert!(result["energy_j"]["separated"].as_f64().unwrap() > 1e3);
    let rms = &result["rms_angle_deg"];
    assert!(rms["passive"].as_f64().unwrap() < 0.2 * rms["natural"].as_f64().unwrap());
}

#[test]
fn synthesize_takes_transfer_responses_across_the_ports() {
    // A series unknown over a 1-ohm shunt: V2/V1 with port 2 open is 1/(Zx + 1), so a
    // first-order low-pass needs Zx = s; I2/V1 with port 2 shorted is -1/Zx (I2 entering).
    let file = bg_file(
        "divider.bg",
        "cauer 1\nmodel divider \"divider\"\n\
         chain divider domain electrical {\n  series unknown Zx\n  shunt 1\n}\n\
         synthesize Zx in divider such that effort(port2)/effort(port1) = 1/(s + 1)\n",
    );
    let v = json(&cauer(&["run", file.to_str().unwrap(), "--json"]));
    let text = v["steps"][0].to_string();
    assert!(text.contains("g21"), "{text}");
    assert!(text.contains("flow at port 2 held at zero"), "{text}");
    let file = bg_file(
        "divider_y.bg",
        "cauer 1\nmodel divider \"divider\"\n\
         chain divider domain electrical {\n  series unknown Zx\n  shunt 1\n}\n\
         synthesize Zx in divider such that flow(port2)/effort(port1) = -1/(2*s)\n\
         check passivity Zx\n",
    );
    let v = json(&cauer(&["run", file.to_str().unwrap(), "--json"]));
    let text = v["steps"][0].to_string();
    assert!(text.contains("y21"), "{text}");
    assert!(text.contains("effort at port 2 held at zero"), "{text}");
    // The solution is the inductor 2 s, which is positive real.
    assert!(
        v["steps"][1].to_string().contains("\"positive_real\":true"),
        "{}",
        v["steps"][1]
    );
    // A ratio of two flows at one port is refused with its position.
    let file = bg_file(
        "divider_bad.bg",
        "cauer 1\nmodel divider \"divider\"\n\
         chain divider domain electrical {\n  series unknown Zx\n  shunt 1\n}\n\
         synthesize Zx in divider such that flow(port1)/flow(port1) = 1\n",
    );
    let out = cauer(&["run", file.to_str().unwrap()]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("at one port") && err.contains("divider_bad.bg:7:"),
        "{err}"
    );
}

#[test]
fn quiet_runs_keep_the_located_error_of_a_failed_step_on_stderr() {
    // The chain's unknown comes out as -s - 2 (the flow is taken entering port 2), which no
    // foster1 network realizes: step 2 fails at run time.
    let path = bg_file(
        "quiet_failure.bg",
        "cauer 1\nchain c domain translational {\n  shunt 1\n  series unknown Z\n}\n\
         synthesize Z in c such that flow(port2)/flow(port1) = 1/(s + 1)\n\
         realize Z form foster1 domain translational\n",
    );
    let p = path.to_str().unwrap();
    for args in [vec!["run", "-q", p], vec!["run", p]] {
        let out = cauer(&args);
        assert_eq!(out.status.code(), Some(1), "{args:?}");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(stderr.contains("error[R007]"), "{args:?}: {stderr}");
        assert!(
            stderr.contains("quiet_failure.bg:7:1"),
            "{args:?}: {stderr}"
        );
        // The sign hint travels with the failure.
        assert!(
            stderr.contains("flow_out(port2)/flow(port1)"),
            "{args:?}: {stderr}"
        );
        // Quiet drops the progress lines only.
        assert_eq!(
            stderr.contains("[1/2]"),
            !args.contains(&"-q"),
            "{args:?}: {stderr}"
        );
    }
}

#[test]
fn realize_form_minimal_lists_the_alternatives() {
    let out = cauer(&[
        "realize",
        "(s^2+s+1)/(s^2+1)",
        "--form",
        "minimal",
        "--domain",
        "translational",
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let m = &v["minimal"];
    assert_eq!(m["alternatives"][0]["topology"], "R1 + (L1 || C1)");
    assert_eq!(m["alternatives"][0]["inerters"], 1);
    assert_eq!(m["minimality"]["status"], "proven");
    let text = cauer(&["realize", "(s^2+s+1)/(s^2+1)", "--form", "minimal"]);
    let t = String::from_utf8_lossy(&text.stdout);
    assert!(
        t.contains("method: minimal") && t.contains("1 alternatives"),
        "{t}"
    );
    let bad = cauer(&["realize", "(s-1)/(s+1)", "--form", "minimal"]);
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("not positive real"));
    let pref = cauer(&[
        "realize", "1/(s+1)", "--form", "minimal", "--prefer", "cheap",
    ]);
    assert!(!pref.status.success());
    assert!(String::from_utf8_lossy(&pref.stderr).contains("inerters, reactive"));
}

/// Long result names give file names shortened with a stable hash (at most 100 bytes, one stem
/// for a figure's SVG and CSV, the names `report.md` links), and a file that cannot be written is
/// reported while the others, `report.md` and `results.json` first, are written.
#[test]
fn long_names_are_shortened_and_a_failed_write_loses_nothing_else() {
    let long = format!("Z{}", "x".repeat(220));
    let file = bg_file(
        "long_names.bg",
        &format!(
            "cauer 1\nparam {long} = (s + 1)/(s + 2)\nplot bode {long}\n\
             realize {long} form foster1 domain electrical as R{long}\n"
        ),
    );
    let out_dir = file.with_file_name("long_names_out");
    let _ = std::fs::remove_dir_all(&out_dir);
    let run = |dir: &std::path::Path| {
        cauer(&[
            "run",
            file.to_str().unwrap(),
            "--out",
            dir.to_str().unwrap(),
            "-q",
        ])
    };
    let out = run(&out_dir);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut names: Vec<String> = std::fs::read_dir(&out_dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert!(names.iter().all(|n| n.len() <= 100), "{names:?}");
    let svg = names
        .iter()
        .find(|n| n.starts_with("bode_") && n.ends_with(".svg"))
        .expect("the Bode plot");
    assert!(names.contains(&svg.replace(".svg", ".csv")), "{names:?}");
    let report = std::fs::read_to_string(out_dir.join("report.md")).unwrap();
    assert!(report.contains(svg.as_str()), "report.md links {svg}");
    // The same names in a second run; a folder where `report.html` goes makes that one write fail.
    let second = file.with_file_name("long_names_out2");
    let _ = std::fs::remove_dir_all(&second);
    std::fs::create_dir_all(second.join("report.html")).unwrap();
    let out = run(&second);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("report.html exists and is not a regular file"),
        "{stderr}"
    );
    assert!(
        stderr.contains("1 file(s) could not be written"),
        "{stderr}"
    );
    for name in names.iter().filter(|n| *n != "report.html") {
        assert!(
            second.join(name).is_file(),
            "{name} was not written: {stderr}"
        );
    }
}
