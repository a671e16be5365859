//! ngspice integration: the emitted SPICE netlist of the flagship's electrical network (eq. 54
//! behind a motor gyrator, `Z_e = K_T^2 / Zred`, errata E6) is simulated with an AC
//! analysis, and the port impedance is compared with `K_T^2 / Zred(jw)` at a set of frequencies.
//!
//! Skips with a visible message when `ngspice` is not installed, unless the environment variable
//! `CI` is set: in CI it must run.

use cauer::emit::Format as FormatArg;

mod common;
use cauer::domain::{Domain, ElectricalMapping};
use cauer::number::rat;
use cauer::poly::{Poly, RationalFunction};
use cauer::realization::Method;
use common::{render, zred};
use num_complex::Complex64;
use std::process::Command;

fn ngspice_available() -> bool {
    Command::new("ngspice")
        .arg("--version")
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false)
}

/// Whether the test may run; panics in CI without ngspice.
fn ready(test: &str) -> bool {
    if ngspice_available() {
        return true;
    }
    if std::env::var_os("CI").is_some() {
        panic!("ngspice is required in CI (apt-get install -y ngspice)");
    }
    eprintln!("SKIPPED {test}: ngspice is not installed (apt-get install -y ngspice)");
    false
}

/// Runs an AC analysis of the subcircuit `name` in `subckt` driven at its pins and returns
/// `(f [Hz], Z(j 2 pi f))` pairs.
fn port_impedance(subckt: &str, name: &str, tag: &str) -> Vec<(f64, Complex64)> {
    port_impedance_at(subckt, name, "in 0", tag)
}

/// As [`port_impedance`], with the instance's pins given (`in 0 0`: the port between `in` and
/// ground, further pins grounded).
fn port_impedance_at(subckt: &str, name: &str, pins: &str, tag: &str) -> Vec<(f64, Complex64)> {
    let dir = std::env::temp_dir().join(format!("cauer-ngspice-{}-{tag}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("ac.txt");
    let deck = format!(
        "* cauer: AC port impedance\n{subckt}V1 in 0 DC 0 AC 1\nX1 {pins} {name}\n.control\nset noaskquit\nset wr_singlescale\nac dec 5 0.001 100\nwrdata {} i(v1)\nquit\n.endc\n.end\n",
        out.display()
    );
    let cir = dir.join("deck.cir");
    std::fs::write(&cir, deck).unwrap();
    let run = Command::new("ngspice")
        .arg("-b")
        .arg(&cir)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "ngspice failed:\n{}\n{}",
        String::from_utf8_lossy(&run.stdout),
        String::from_utf8_lossy(&run.stderr)
    );
    let data = std::fs::read_to_string(&out).unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    let mut v = Vec::new();
    for line in data.lines() {
        let cols: Vec<f64> = line
            .split_whitespace()
            .filter_map(|t| t.parse().ok())
            .collect();
        if cols.len() < 3 {
            continue;
        }
        // The source current flows into its + node from the circuit: the port current is -i(v1).
        let i = -Complex64::new(cols[1], cols[2]);
        v.push((cols[0], Complex64::new(1.0, 0.0) / i));
    }
    assert!(
        v.len() >= 20,
        "only {} frequencies read from ngspice:\n{data}",
        v.len()
    );
    v
}

#[test]
fn brune_coupled_inductors_in_ngspice() {
    if !ready("brune_coupled_inductors_in_ngspice") {
        return;
    }
    // Z = (s^2 + s + 1)/(s^2 + s + 4): one Brune section with perfectly coupled inductors (K = 1).
    let r = |n: i64| rat(n);
    let z = RationalFunction::new(
        Poly::from_descending(vec![r(1), r(1), r(1)]),
        Poly::from_descending(vec![r(1), r(1), r(4)]),
    )
    .unwrap();
    let domain = Domain::Electrical {
        mapping: ElectricalMapping::Impedance,
    };
    let subckt = render(&z, Method::Brune, &domain, FormatArg::Spice, "BRUNE").unwrap();
    assert!(subckt.contains("\nK1 "), "{subckt}");
    let zf = z.map_f64();
    for (f, zs) in port_impedance(&subckt, "BRUNE", "brune") {
        let want = zf.eval_complex(Complex64::new(0.0, 2.0 * std::f64::consts::PI * f));
        let err = (zs - want).norm() / want.norm();
        assert!(
            err < 1e-6,
            "f = {f} Hz: ngspice {zs}, Z {want}, relative error {err:.2e}\n{subckt}"
        );
    }
}

#[test]
fn flagship_electrical_network_in_ngspice() {
    if !ready("flagship_electrical_network_in_ngspice") {
        return;
    }
    let z = zred();
    let kt = 100.0;
    let domain = Domain::Electrical {
        mapping: ElectricalMapping::Motor { kt: rat(100) },
    };
    let subckt = render(&z, Method::Ladder, &domain, FormatArg::Spice, "ZRED").unwrap();
    let zf = z.map_f64();
    for (f, z_spice) in port_impedance(&subckt, "ZRED", "flagship") {
        let w = 2.0 * std::f64::consts::PI * f;
        let want = Complex64::new(kt * kt, 0.0) / zf.eval_complex(Complex64::new(0.0, w));
        let err = (z_spice - want).norm() / want.norm();
        assert!(
            err < 1e-6,
            "f = {f} Hz: ngspice {z_spice}, K_T^2/Zred {want}, relative error {err:.2e}"
        );
    }
}

/// Checks `want(w)` against ngspice at every frequency of the sweep (at least 20) to 1e-6.
fn compare(
    points: &[(f64, Complex64)],
    want: &dyn Fn(f64) -> Complex64,
    what: &str,
    netlist: &str,
) {
    assert!(points.len() >= 20);
    for &(f, z) in points {
        let w = 2.0 * std::f64::consts::PI * f;
        let want = want(w);
        let err = (z - want).norm() / want.norm();
        assert!(
            err < 1e-6,
            "{what}, f = {f} Hz: ngspice {z}, expected {want}, relative error {err:.2e}\n{netlist}"
        );
    }
}

#[test]
fn mechanical_networks_in_ngspice_by_the_force_current_analogy() {
    if !ready("mechanical_networks_in_ngspice_by_the_force_current_analogy") {
        return;
    }
    // Translational and rotational ladders of Zred: V = velocity, I = force, so V/I = 1/Z.
    let z = zred();
    let zf = z.map_f64();
    for (domain, name) in [
        (
            Domain::Translational {
                frame: cauer::domain::Frame::Floating,
            },
            "Zmech",
        ),
        (Domain::Rotational, "Zrot"),
    ] {
        let netlist = render(&z, Method::Ladder, &domain, FormatArg::Spice, name).unwrap();
        assert!(
            netlist.contains(&format!(".subckt {name} p n")),
            "{netlist}"
        );
        assert!(
            netlist.contains("damper c") || netlist.contains("rotary damper c"),
            "{netlist}"
        );
        let points = port_impedance(&netlist, name, name);
        let mobility: Vec<(f64, Complex64)> = points
            .iter()
            .map(|&(f, v_over_i)| (f, Complex64::new(1.0, 0.0) / v_over_i))
            .collect();
        compare(
            &mobility,
            &|w| zf.eval_complex(Complex64::new(0.0, w)),
            name,
            &netlist,
        );
    }
}

#[test]
fn motor_gyrator_couples_shaft_and_winding_in_ngspice() {
    if !ready("motor_gyrator_couples_shaft_and_winding_in_ngspice") {
        return;
    }
    // At the shaft of the motor whose winding carries the network K_T^2/Zred, ngspice sees Zred.
    let z = zred();
    let zf = z.map_f64();
    let domain = Domain::Electrical {
        mapping: ElectricalMapping::Motor { kt: rat(100) },
    };
    let netlist = render(&z, Method::Ladder, &domain, FormatArg::Spice, "Zelec").unwrap();
    assert!(
        netlist.contains(".subckt Zelec_gy sp sn wp wn"),
        "{netlist}"
    );
    assert!(
        netlist.contains(".subckt Zelec_shaft sp sn wn"),
        "{netlist}"
    );
    let shaft = port_impedance_at(&netlist, "Zelec_shaft", "in 0 0", "shaft");
    compare(
        &shaft,
        &|w| zf.eval_complex(Complex64::new(0.0, w)),
        "shaft",
        &netlist,
    );
    let winding = port_impedance(&netlist, "Zelec", "winding");
    compare(
        &winding,
        &|w| Complex64::new(1e4, 0.0) / zf.eval_complex(Complex64::new(0.0, w)),
        "winding",
        &netlist,
    );
}

#[test]
fn run_writes_a_netlist_for_every_realized_network_that_ngspice_simulates() {
    if !ready("run_writes_a_netlist_for_every_realized_network_that_ngspice_simulates") {
        return;
    }
    // Every `realize` step of the examples, in every domain: the netlist `cauer run --out`
    // writes, simulated by ngspice, has the port impedance of the realized function.
    let mut checked = 0;
    for example in [
        "submarine_actuator",
        "suspension_strut",
        "butterworth_filter",
    ] {
        let path = format!("examples/{example}.bg");
        let source = std::fs::read_to_string(&path).unwrap();
        let loaded = cauer::model::load(&path, &source).unwrap();
        let report = cauer::model::run(&loaded, &cauer::model::RunOptions { figures: true });
        for n in report.realizations() {
            let file = format!("{}.cir", n.result);
            let netlist = &report
                .files
                .iter()
                .find(|f| f.name == file)
                .unwrap_or_else(|| panic!("{example}: no {file}"))
                .contents;
            let name = cauer::emit::spice::subckt_name(&n.result);
            assert!(
                netlist.contains(&format!(".subckt {name} p n")),
                "{netlist}"
            );
            let z = report
                .function(&n.target)
                .or_else(|| {
                    let v = loaded.elab.env.get(&n.target)?;
                    let (num, den) = v.to_univariate("s").ok()?;
                    RationalFunction::new(Poly::from_ascending(num), Poly::from_ascending(den)).ok()
                })
                .unwrap_or_else(|| panic!("{example}: no function {}", n.target));
            let zf = z.map_f64();
            let at = |w: f64| zf.eval_complex(Complex64::new(0.0, w));
            let tag = format!("{example}-{}", n.result);
            match n.domain {
                "translational" | "rotational" => {
                    assert!(netlist.contains("force-current analogy"), "{netlist}");
                    let mobility: Vec<(f64, Complex64)> = port_impedance(netlist, &name, &tag)
                        .into_iter()
                        .map(|(f, v_over_i)| (f, Complex64::new(1.0, 0.0) / v_over_i))
                        .collect();
                    compare(&mobility, &at, &tag, netlist);
                }
                _ if netlist.contains(&format!(".subckt {name}_shaft")) => {
                    let shaft = port_impedance_at(
                        netlist,
                        &format!("{name}_shaft"),
                        "in 0 0",
                        &format!("{tag}-shaft"),
                    );
                    compare(&shaft, &at, &tag, netlist);
                }
                _ => compare(&port_impedance(netlist, &name, &tag), &at, &tag, netlist),
            }
            checked += 1;
        }
    }
    assert!(checked >= 10, "only {checked} networks checked");
}

/// Runs the AC sweep of a ladder netlist of `cauer::emit::ladder::spice` (its `.ac` line moved
/// into a control block) and returns `(f [Hz], v(out))` pairs.
fn ladder_response(netlist: &str, tag: &str) -> Vec<(f64, Complex64)> {
    let dir = std::env::temp_dir().join(format!("cauer-ngspice-{}-{tag}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("ac.txt");
    let ac = netlist
        .lines()
        .find(|l| l.starts_with(".ac "))
        .unwrap_or_else(|| panic!("no .ac line:\n{netlist}"))
        .trim_start_matches('.');
    let body: String = netlist
        .lines()
        .filter(|l| !l.starts_with(".ac ") && *l != ".end")
        .map(|l| format!("{l}\n"))
        .collect();
    let deck = format!(
        "{body}.control\nset noaskquit\nset wr_singlescale\n{ac}\nwrdata {} v(out)\nquit\n.endc\n.end\n",
        out.display()
    );
    let cir = dir.join("deck.cir");
    std::fs::write(&cir, deck).unwrap();
    let run = Command::new("ngspice")
        .arg("-b")
        .arg(&cir)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "ngspice failed:\n{}\n{}",
        String::from_utf8_lossy(&run.stdout),
        String::from_utf8_lossy(&run.stderr)
    );
    let data = std::fs::read_to_string(&out).unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    let v: Vec<(f64, Complex64)> = data
        .lines()
        .filter_map(|line| {
            let cols: Vec<f64> = line
                .split_whitespace()
                .filter_map(|t| t.parse().ok())
                .collect();
            (cols.len() >= 3).then(|| (cols[0], Complex64::new(cols[1], cols[2])))
        })
        .collect();
    assert!(v.len() >= 40, "only {} frequencies read:\n{data}", v.len());
    v
}

#[test]
fn two_port_ladders_of_the_elliptic_example_in_ngspice() {
    if !ready("two_port_ladders_of_the_elliptic_example_in_ngspice") {
        return;
    }
    // `examples/elliptic_filter.bg` realizes an elliptic and a Butterworth low-pass of order 5
    // between 50 Ohm terminations; the netlists `cauer run --out` writes, simulated by ngspice,
    // give v(out) = H(jw), the transfer from the source's EMF to the load.
    let path = "examples/elliptic_filter.bg";
    let source = std::fs::read_to_string(path).unwrap();
    let loaded = cauer::model::load(path, &source).unwrap();
    let report = cauer::model::run(&loaded, &cauer::model::RunOptions { figures: true });
    let mut checked = 0;
    for l in report.ladders() {
        let file = format!("{}.cir", l.result);
        let netlist = &report
            .files
            .iter()
            .find(|f| f.name == file)
            .unwrap_or_else(|| panic!("no {file}"))
            .contents;
        assert_eq!(l.realization.ladder.arms.len(), 5, "{netlist}");
        let h = l.realization.transfer.map_f64();
        let mut worst = 0.0f64;
        for (f, v) in ladder_response(netlist, &l.result) {
            let want = h.eval_complex(Complex64::new(0.0, 2.0 * std::f64::consts::PI * f));
            // |H| <= 1/2 here: the difference of the magnitudes, absolute.
            worst = worst.max((v.norm() - want.norm()).abs());
        }
        assert!(
            worst < 1e-6,
            "{}: max ||v(out)| - |H|| = {worst:.2e}\n{netlist}",
            l.result
        );
        eprintln!("{}: max ||v(out)| - |H(jw)|| = {worst:.2e}", l.result);
        checked += 1;
    }
    assert_eq!(checked, 2);
}
