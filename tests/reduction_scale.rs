//! Reduction at scale: passivity verdicts of high-order reduced models, MIMO systems, the
//! measured error against a dense evaluation, and bad input.

use cauer::reduction::hinf::sigma_max_dense;
use cauer::reduction::popov::{passivity_verdict, PassivityTest};
use cauer::reduction::{
    reduce_report, MeasureOptions, OrderChoice, ReduceOptions, ReductionError, ReductionMethod,
    StateSpace,
};
use faer::Mat;

/// A passive RLC ladder of order `2 k`: node `i` has a capacitor `c_i` and a conductance `g_i`
/// to ground, an inductor `l_i` with series resistance `r_i` joins node `i` to node `i + 1` (the
/// last one to ground), current in at node 0 through a series resistor `r0`, voltage out.
/// States: the `k` capacitor voltages, then the `k` inductor currents.
fn rlc_ladder(k: usize, r0: f64) -> StateSpace {
    let n = 2 * k;
    let mut a = Mat::<f64>::zeros(n, n);
    for i in 0..k {
        let c = 1.0 + 0.5 * ((i * 7) % 5) as f64 / 5.0;
        let g = 0.02 + 0.01 * ((i * 3) % 4) as f64;
        let l = 1.0 + 0.3 * ((i * 5) % 7) as f64 / 7.0;
        let r = 0.01 + 0.02 * ((i * 11) % 3) as f64;
        // C v_i' = i_{i-1} - i_i - g v_i.
        a[(i, i)] = -g / c;
        if i > 0 {
            a[(i, k + i - 1)] = 1.0 / c;
        }
        a[(i, k + i)] = -1.0 / c;
        // L i_i' = v_i - v_{i+1} - r i_i.
        a[(k + i, i)] = 1.0 / l;
        if i + 1 < k {
            a[(k + i, i + 1)] = -1.0 / l;
        }
        a[(k + i, k + i)] = -r / l;
    }
    let c0 = 1.0 + 0.0;
    let b = Mat::from_fn(n, 1, |i, _| if i == 0 { 1.0 / c0 } else { 0.0 });
    let c = Mat::from_fn(1, n, |_, j| if j == 0 { 1.0 } else { 0.0 });
    StateSpace::new(a, b, c, Mat::from_fn(1, 1, |_, _| r0)).unwrap()
}

fn opts(order: usize, method: ReductionMethod) -> ReduceOptions {
    ReduceOptions {
        order: OrderChoice::Fixed(order),
        method,
        stable_part_only: false,
    }
}

#[test]
fn positive_real_truncation_of_a_ladder_of_order_200_is_positive_real() {
    let sys = rlc_ladder(100, 0.5);
    let full = passivity_verdict(&sys).unwrap();
    assert!(full.positive_real, "the ladder itself: {full:?}");
    let rep = reduce_report(
        &sys,
        &opts(20, ReductionMethod::PositiveRealBalanced),
        &MeasureOptions {
            hinf_error: false,
            passivity: true,
        },
    )
    .unwrap();
    let v = rep.passivity.expect("a square stable model is tested");
    assert_eq!(v.test, PassivityTest::Hamiltonian);
    assert!(v.positive_real, "{v:?}");
    assert!(v.bands.is_empty());

    // Perturb the reduced model: subtract a resonance k s / (s^2 + 2 zeta w0 s + w0^2), whose
    // real part peaks at k / (2 zeta w0) at w0, above Re Zr(j w0).
    let zr = &rep.reduced;
    let w0: f64 = 0.7;
    let zeta = 0.02;
    let re_at = zr.eval_jw(w0).re;
    let kk = 2.0 * zeta * w0 * 2.0 * re_at;
    let bump = StateSpace::new(
        Mat::from_fn(2, 2, |i, j| {
            [[0.0, 1.0], [-w0 * w0, -2.0 * zeta * w0]][i][j]
        }),
        Mat::from_fn(2, 1, |i, _| [0.0, 1.0][i]),
        Mat::from_fn(1, 2, |_, j| [0.0, kk][j]),
        Mat::zeros(1, 1),
    )
    .unwrap();
    let pert = zr.difference(&bump).unwrap();
    let v = passivity_verdict(&pert).unwrap();
    assert!(!v.positive_real, "{v:?}");
    assert_eq!(v.test, PassivityTest::Hamiltonian);
    assert!(!v.bands.is_empty());
    let band = v
        .bands
        .iter()
        .find(|b| b.from <= w0 && w0 <= b.to)
        .unwrap_or_else(|| panic!("no band around w0: {:?}", v.bands));
    // The edges are where Re Z(jw) = 0, and the inside is negative.
    for edge in [band.from, band.to] {
        let re = pert.eval_jw(edge).re;
        assert!(re.abs() < 1e-6 * re_at, "Re Z at {edge} = {re}");
    }
    assert!(pert.eval_jw(w0).re < 0.0);
    assert!(band.min_eigenvalue < 0.0);
}

fn lcg(seed: &mut u64) -> f64 {
    *seed = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    ((*seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
}

fn random_stable(n: usize, m: usize, p: usize, seed: &mut u64) -> StateSpace {
    let a = Mat::from_fn(n, n, |_, _| lcg(seed) / (n as f64).sqrt());
    let max_re = a
        .eigenvalues()
        .unwrap()
        .iter()
        .map(|z| z.re)
        .fold(f64::NEG_INFINITY, f64::max);
    StateSpace::new(
        Mat::from_fn(n, n, |i, j| {
            a[(i, j)] - if i == j { max_re + 0.05 } else { 0.0 }
        }),
        Mat::from_fn(n, m, |_, _| lcg(seed)),
        Mat::from_fn(p, n, |_, _| lcg(seed)),
        Mat::from_fn(p, m, |_, _| 0.3 * lcg(seed)),
    )
    .unwrap()
}

#[test]
fn mimo_reduction_with_measured_error() {
    let mut seed = 17;
    for (n, m, p) in [(30, 2, 3), (40, 3, 3)] {
        let sys = random_stable(n, m, p, &mut seed);
        let rep = reduce_report(
            &sys,
            &opts(8, ReductionMethod::Balanced),
            &MeasureOptions::default(),
        )
        .unwrap();
        assert_eq!(rep.reduced.order(), 8);
        assert_eq!((rep.reduced.inputs(), rep.reduced.outputs()), (m, p));
        let h = rep.hinf_error.unwrap();
        assert!(h.value <= rep.error_bound * (1.0 + 1e-9), "{h:?}");
        assert!(h.value <= h.upper);
        // The measured value is attained, and no dense sample beats the certified upper bound.
        let err = sys.difference(&rep.reduced).unwrap();
        if h.omega.is_finite() {
            let at = sigma_max_dense(&err, h.omega);
            assert!(
                (at - h.value).abs() <= 1e-9 * h.value,
                "{at} vs {}",
                h.value
            );
        }
        let worst = (0..400)
            .map(|k| 10f64.powf(-3.0 + 6.0 * k as f64 / 399.0))
            .map(|w| sigma_max_dense(&err, w))
            .fold(0.0, f64::max);
        assert!(worst <= h.upper, "{worst} > {}", h.upper);
        if m == p {
            assert!(rep.passivity.is_some());
        } else {
            assert!(rep.passivity.is_none() && rep.passivity_not_tested.is_some());
        }
        // Match-DC keeps the DC gain of a MIMO system.
        let dc = reduce_report(
            &sys,
            &opts(8, ReductionMethod::MatchDc),
            &MeasureOptions::default(),
        )
        .unwrap();
        let (g0, gr0) = (sys.dc_gain(), dc.reduced.dc_gain());
        assert!((&g0 - &gr0).norm_max() < 1e-8 * g0.norm_max());
    }
}

#[test]
fn bench_system_error_agrees_with_a_dense_sweep() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/benches/data/ss_n50.json"
    ))
    .unwrap();
    #[derive(serde::Deserialize)]
    #[allow(non_snake_case)]
    struct F {
        A: Vec<Vec<f64>>,
        B: Vec<Vec<f64>>,
        C: Vec<Vec<f64>>,
        D: Vec<Vec<f64>>,
    }
    let f: F = serde_json::from_str(&text).unwrap();
    let sys = StateSpace::from_rows(&f.A, &f.B, &f.C, &f.D).unwrap();
    let rep = reduce_report(
        &sys,
        &opts(12, ReductionMethod::Balanced),
        &MeasureOptions::default(),
    )
    .unwrap();
    let h = rep.hinf_error.unwrap();
    let err = sys.difference(&rep.reduced).unwrap();
    let worst = (0..2000)
        .map(|k| 10f64.powf(-3.0 + 6.0 * k as f64 / 1999.0))
        .map(|w| sigma_max_dense(&err, w))
        .fold(0.0, f64::max);
    assert!(
        worst <= h.upper && h.value >= worst * (1.0 - 1e-9),
        "{worst} {h:?}"
    );
    assert!(h.iterations <= 3, "{h:?}");
    let v = rep.passivity.unwrap();
    assert_eq!(v.test, PassivityTest::Hamiltonian);
}

#[test]
fn bad_input_is_named() {
    // Unstable: the pole is named.
    let a = Mat::from_fn(2, 2, |i, j| if i == j { [0.5, -1.0][i] } else { 0.0 });
    let sys = StateSpace::new(
        a,
        Mat::from_fn(2, 1, |_, _| 1.0),
        Mat::from_fn(1, 2, |_, _| 1.0),
        Mat::zeros(1, 1),
    )
    .unwrap();
    let e = reduce_report(
        &sys,
        &opts(1, ReductionMethod::Balanced),
        &MeasureOptions::default(),
    )
    .unwrap_err();
    assert!(
        matches!(e, ReductionError::Unstable { re, .. } if (re - 0.5).abs() < 1e-12),
        "{e}"
    );
    // Order 0 and above the minimal order.
    let sys = random_stable(6, 1, 1, &mut 5);
    let e = reduce_report(
        &sys,
        &opts(0, ReductionMethod::Balanced),
        &MeasureOptions::default(),
    )
    .unwrap_err();
    assert_eq!(e, ReductionError::ZeroOrder);
    let e = reduce_report(
        &sys,
        &opts(7, ReductionMethod::Balanced),
        &MeasureOptions::default(),
    )
    .unwrap_err();
    assert!(matches!(e, ReductionError::OrderTooLarge { .. }), "{e}");
    // Non-finite and mismatched matrices.
    let bad = StateSpace::new(
        Mat::from_fn(2, 2, |_, _| f64::NAN),
        Mat::zeros(2, 1),
        Mat::zeros(1, 2),
        Mat::zeros(1, 1),
    )
    .unwrap_err();
    assert_eq!(bad, ReductionError::NonFinite { what: "A" });
    let bad = StateSpace::new(
        Mat::zeros(2, 3),
        Mat::zeros(2, 1),
        Mat::zeros(1, 2),
        Mat::zeros(1, 1),
    )
    .unwrap_err();
    assert!(matches!(
        bad,
        ReductionError::DimensionMismatch { what: "A", .. }
    ));
    let bad = StateSpace::new(
        Mat::zeros(2, 2),
        Mat::zeros(3, 1),
        Mat::zeros(1, 2),
        Mat::zeros(1, 1),
    )
    .unwrap_err();
    assert!(matches!(
        bad,
        ReductionError::DimensionMismatch { what: "B", .. }
    ));
}

/// The dense Gramian route agrees with the sparse one (low-rank ADI) on the stiff RC line.
/// Before the fix of `lyapunov::hammarling` (the leading block of the residual factor squared
/// into the subnormal range), the dense route gave sigma_1 = 15.5 instead of 171.2 at n = 400
/// on nalgebra's Schur form and 11.0 instead of 427.7 at n = 1000.
#[test]
fn dense_and_sparse_hankel_singular_values_agree_on_the_rc_line() {
    use cauer::reduction::lradi::{sparse_balanced_truncation, AdiOptions};
    use cauer::reduction::lyapunov::gramian_factors;
    use cauer::reduction::schur::{real_schur, real_schur_francis};
    use cauer::reduction::sparse::rc_line;
    for n in [400, 1000] {
        let rc = rc_line(n);
        let sparse =
            sparse_balanced_truncation(&rc, OrderChoice::Fixed(20), &AdiOptions::default())
                .unwrap();
        let dense_sys = rc.to_dense();
        let mut routes = vec![("default", real_schur(&dense_sys.A).unwrap())];
        if n <= 400 {
            routes.push(("francis", real_schur_francis(&dense_sys.A).unwrap()));
        }
        for (route, schur) in routes {
            let f = gramian_factors(&schur, &dense_sys.B, &dense_sys.C).unwrap();
            let mut dense = f.product.singular_values().unwrap();
            dense.sort_by(|a, b| b.total_cmp(a));
            // Every value above 1e-8 of the largest (the sparse factors resolve no more).
            let mut k = 0;
            while sparse.hsv[k] > 1e-8 * sparse.hsv[0] {
                let rel = (dense[k] - sparse.hsv[k]).abs() / sparse.hsv[k];
                let tol = if sparse.hsv[k] > 1e-4 * sparse.hsv[0] {
                    1e-6
                } else {
                    1e-3
                };
                assert!(
                    rel < tol,
                    "n = {n}, {route}: sigma_{} dense {} sparse {} ({rel:e})",
                    k + 1,
                    dense[k],
                    sparse.hsv[k]
                );
                k += 1;
            }
            assert!(k >= 8, "n = {n}: {k} values compared");
        }
    }
}

/// A two-port RLC ladder as a bond graph: a voltage source at each end (the one at port 2 with
/// its bond pointing into it), five storage elements.
const LADDER_BG: &str = "cauer 1
bondgraph lad domain electrical {
  Se V1 ; 1 a ; R R1 = 1 ; I L1 = 1 ; 0 b ; C C1 = 1 ; 1 c ; R R2 = 2 ; I L2 = 1/2
  0 d ; C C2 = 2 ; 1 e ; I L3 = 1 ; R R3 = 1 ; Se V2
  bond V1 -> a ; bond a -> R1 ; bond a -> L1 ; bond a -> b ; bond b -> C1 ; bond b -> c
  bond c -> R2 ; bond c -> L2 ; bond c -> d ; bond d -> C2 ; bond d -> e ; bond e -> L3
  bond e -> R3 ; bond e -> V2
}
";

/// The port state equations of a bond graph two-port (`reduce state of`): square, with the
/// power-conjugate outputs signed so that the admittance matrix of a passive graph is positive
/// real (the flow at port 2 is taken out of the source although its bond points into it), and
/// their MIMO reduction with a measured error within the bound.
#[test]
fn a_bond_graph_two_port_is_reduced_as_a_mimo_system() {
    let loaded = cauer::model::load("lad.bg", LADDER_BG).unwrap_or_else(|e| panic!("{e}"));
    let ports = cauer::model::derive::port_state_space(&loaded.model, &loaded.elab, "lad").unwrap();
    assert_eq!(ports.inputs, ["V1", "V2"]);
    assert_eq!(ports.states.len(), 5);
    assert!(ports.outputs[1].starts_with('-'), "{:?}", ports.outputs);
    let sys = &ports.system;
    // At DC the inductors short the capacitors' branches out: Y(0) is the conductance matrix
    // of the resistive path R1 + R2 + R3 = 4 ohm between the ports, with both flows entering.
    let y0 = sys.dc_gain();
    let g = 1.0 / 4.0;
    for (i, j, want) in [(0, 0, g), (0, 1, -g), (1, 0, -g), (1, 1, g)] {
        assert!(
            (y0[(i, j)] - want).abs() < 1e-12,
            "Y0[{i},{j}] = {}",
            y0[(i, j)]
        );
    }
    let full = passivity_verdict(sys).unwrap();
    assert!(full.positive_real, "{full:?}");
    let opts = ReduceOptions {
        order: OrderChoice::Fixed(3),
        method: ReductionMethod::Balanced,
        stable_part_only: false,
    };
    let rep = reduce_report(sys, &opts, &MeasureOptions::default()).unwrap();
    assert_eq!(rep.hsv.len(), 5);
    assert_eq!((rep.reduced.A.nrows(), rep.reduced.B.ncols()), (3, 2));
    assert_eq!(rep.reduced.C.nrows(), 2);
    let h = rep.hinf_error.unwrap();
    assert!(h.value <= rep.error_bound * (1.0 + 1e-9) && h.upper >= h.value);
    // The measured error is the largest singular value of the 2 x 2 difference at its peak.
    let err = sys.difference(&rep.reduced).unwrap();
    let dense = sigma_max_dense(&err, h.omega);
    assert!(
        (dense - h.value).abs() <= 1e-9 * h.value,
        "{dense} vs {}",
        h.value
    );
    assert!(rep.passivity.is_some(), "{:?}", rep.passivity_not_tested);
}

/// The sparse JSON form `{"n": N, "triplets": [[i, j, v], ..]}` of `A`, as `cauer reduce --ss`
/// reads it, with dense `B`, `C` and a zero `D` (SISO).
fn triplet_json(n: usize, triplets: &[(usize, usize, f64)], b: &[f64], c: &[f64]) -> String {
    serde_json::json!({
        "A": {"n": n, "triplets": triplets.iter().map(|&(i, j, v)| serde_json::json!([i, j, v])).collect::<Vec<_>>()},
        "B": b.iter().map(|v| vec![*v]).collect::<Vec<_>>(),
        "C": [c],
        "D": [[0.0]],
    })
    .to_string()
}

/// The sparse system of a triplet list (dense `B`, `C`, zero `D`).
fn sparse_system(
    n: usize,
    triplets: &[(usize, usize, f64)],
    b: &[f64],
    c: &[f64],
) -> cauer::reduction::sparse::SparseStateSpace {
    let a = cauer::reduction::sparse::SparseMatrix::from_triplets(n, triplets.to_vec()).unwrap();
    cauer::reduction::sparse::SparseStateSpace::new(
        &a,
        Mat::from_fn(n, 1, |i, _| b[i]),
        Mat::from_fn(1, n, |_, j| c[j]),
        Mat::zeros(1, 1),
    )
    .unwrap()
}

/// A sparse `A` with the eigenvalues `-1` and `a1 = 1` (and `-a1`): the Ritz values give the
/// shift `p = -1`, and `A + p I` is singular (`-p = 1` is an eigenvalue); with other right-hand
/// sides the Ritz value is off by rounding, `A + p I` only numerically singular, and the
/// iteration used to diverge to an infinite residual instead of naming the shift.
const SINGULAR_SHIFT: [(usize, usize, f64); 4] =
    [(0, 0, -1.0), (1, 1, 1.0), (2, 2, -1.0), (0, 1, 0.3)];

/// Lightly damped oscillators (damping 1e-7) at frequencies spread over four decades: each ADI
/// step removes almost nothing from the residual at the frequencies its shift is not at, so 400
/// steps leave it near 1.
fn slow_oscillators(n: usize) -> Vec<(usize, usize, f64)> {
    let mut t = Vec::new();
    for k in (0..n).step_by(2) {
        let w = 10f64.powf(-2.0 + 4.0 * k as f64 / n as f64);
        t.extend([
            (k, k, -1e-7),
            (k + 1, k + 1, -1e-7),
            (k, k + 1, w),
            (k + 1, k, -w),
        ]);
    }
    t
}

/// A singular ADI shift and a non-convergent ADI iteration are named errors with their data,
/// in the library and in `cauer reduce --ss` on the sparse JSON form.
#[test]
fn singular_shift_and_adi_non_convergence_are_named() {
    use cauer::reduction::lradi::{sparse_balanced_truncation, AdiOptions};
    for b0 in [0.3, 0.7, 1.3] {
        let sys = sparse_system(3, &SINGULAR_SHIFT, &[b0, 0.2, 0.1], &[1.0; 3]);
        let e = sparse_balanced_truncation(&sys, OrderChoice::Fixed(1), &AdiOptions::default())
            .unwrap_err();
        assert!(
            matches!(e, ReductionError::SingularShift { re, im } if (re + 1.0).abs() < 1e-9 && im == 0.0),
            "b0 = {b0}: {e}"
        );
        assert!(e.to_string().contains("right half plane"), "{e}");
    }
    let n = 200;
    let slow = slow_oscillators(n);
    let sys = sparse_system(n, &slow, &[1.0; 200], &[1.0; 200]);
    let opts = AdiOptions::default();
    let e = sparse_balanced_truncation(&sys, OrderChoice::Fixed(4), &opts).unwrap_err();
    match e {
        ReductionError::AdiNoConvergence {
            gramian,
            steps,
            residual,
        } => {
            assert_eq!(gramian, "controllability");
            assert!(
                steps >= opts.max_steps && steps <= opts.max_steps + 1,
                "{steps}"
            );
            assert!(residual.is_finite() && residual > 0.5, "{residual}");
        }
        e => panic!("{e}"),
    }
    // The same through the command, from the JSON form.
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("reduction_scale");
    std::fs::create_dir_all(&dir).unwrap();
    let cases = [
        (
            "singular_shift.json",
            triplet_json(3, &SINGULAR_SHIFT, &[0.7, 0.2, 0.1], &[1.0; 3]),
            vec![
                "the ADI shift p = -",
                "singular",
                "right half plane",
                "--stable-part",
            ],
        ),
        (
            "slow_adi.json",
            triplet_json(n, &slow, &[1.0; 200], &[1.0; 200]),
            vec!["did not converge in 40", "relative residual 9."],
        ),
    ];
    for (name, text, wants) in cases {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_cauer"))
            .args([
                "reduce",
                "--ss",
                path.to_str().unwrap(),
                "--order",
                "1",
                "--json",
            ])
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(1), "{name}");
        let err = String::from_utf8_lossy(&out.stderr);
        for want in wants {
            assert!(err.contains(want), "{name}: {err}");
        }
        assert!(out.stdout.is_empty(), "{name}");
    }
}
