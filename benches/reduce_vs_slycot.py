#!/usr/bin/env python3
"""The whole `cauer reduce --ss FILE --order R --json`, as a process, side by side with SLICOT.

SLICOT is called through slycot (install it for this script only, e.g. in a venv:
`python3 -m venv /tmp/venv && /tmp/venv/bin/pip install numpy slycot`). Run with
`OPENBLAS_NUM_THREADS=1` and nothing else running, from the repository root, after
`cargo build --release`:

    OPENBLAS_NUM_THREADS=1 /tmp/venv/bin/python benches/reduce_vs_slycot.py [--generate 800]

(`SIZES="200 400"` restricts the shipped systems that are run.)

For each system `benches/data/ss_n{n}.json` (and `target/bench-data/ss_n800.json` when generated)
it reports medians (wall time, and CPU time user + sys in a second table) of:
- AB09AD (balanced truncation to r = n/4, square-root method, no equilibration), in process;
- AB13DD (the L-infinity norm of the error system G - Gr, tol 1e-10), in process;
- `cauer reduce --ss FILE --order r --json` and the same with `--no-hinf`, as processes
  (including process start, JSON reading and writing);
and the relative difference between cauer's measured error and AB13DD's on the same G - Gr.

Both are then compared with a reference: `sigma_max(G(jw) - Gr(jw))` at cauer's and at AB13DD's
peak frequency (the larger of the two), each `(jw I - A)^{-1} B` solved in double precision and
refined three times with residuals in extended precision (`numpy.longdouble`, 64-bit mantissa on
x86) and `G - Gr` formed in extended precision. The error system subtracts two responses of
similar size (`|G| / |G - Gr|` is about 5e4 on the bench system of order 400), so any method
that evaluates them in double precision, AB13DD included, carries an error of about
`eps cond |G| / |G - Gr|` in the norm; the reference does not.

The slycot times exclude Python's start-up and `import slycot` (about 0.3 s), which favours
slycot; the cauer times include everything a user waits for.
"""

import json
import os
import resource
import statistics
import subprocess
import sys
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CAUER = os.path.join(ROOT, "target", "release", "cauer")


def load(path):
    with open(path) as f:
        d = json.load(f)
    return d, [np.array(d[k], dtype=float) for k in "ABCD"]


def generate(n, seed):
    """A random stable SISO system of the bench kind: A = Q blockdiag(L) Q^T."""
    rng = np.random.default_rng(seed)
    blocks = []
    k = 0
    while k < n:
        re = -(10.0 ** rng.uniform(-2.0, 2.0))
        if k + 1 < n and rng.uniform() < 0.4:
            im = 10.0 ** rng.uniform(-2.0, 2.0)
            blocks.append(np.array([[re, im], [-im, re]]))
            k += 2
        else:
            blocks.append(np.array([[re]]))
            k += 1
    l = np.zeros((n, n))
    k = 0
    for b in blocks:
        s = b.shape[0]
        l[k : k + s, k : k + s] = b
        k += s
    q, _ = np.linalg.qr(rng.standard_normal((n, n)))
    a = q @ l @ q.T
    b = rng.standard_normal((n, 1))
    c = rng.standard_normal((1, n))
    d = rng.standard_normal((1, 1))
    return {
        "format": "bench-ref-statespace-v1",
        "n": n,
        "m": 1,
        "p": 1,
        "seed": seed,
        "r_for_balred": n // 4,
        "A": a.tolist(),
        "B": b.tolist(),
        "C": c.tolist(),
        "D": d.tolist(),
    }


# CPU time (user + sys) of each timed call, next to its wall time: on a loaded machine the wall
# time swings with the load, the CPU time much less. The medians are kept by label.
CPU = {}


def median_time(f, repeats, label=None):
    ts = []
    cs = []
    out = None
    for _ in range(repeats):
        c0 = time.process_time()
        t0 = time.perf_counter()
        out = f()
        ts.append(time.perf_counter() - t0)
        cs.append(time.process_time() - c0)
    if label:
        CPU[label] = statistics.median(cs)
    return statistics.median(ts), out


def slycot_times(a, b, c, d, r, repeats):
    import slycot

    n = a.shape[0]

    def bt():
        return slycot.ab09ad("C", "B", "N", n, 1, 1, a.copy(), b.copy(), c.copy(), nr=r, tol=0.0)

    t_bt, (nr, ar, br, cr, hsv) = median_time(bt, repeats, "ab09ad")
    ne = n + nr
    ae = np.zeros((ne, ne))
    ae[:n, :n] = a
    ae[n:, n:] = ar[:nr, :nr]
    be = np.vstack([b, br[:nr, :]])
    ce = np.hstack([c, -cr[:, :nr]])
    de = np.zeros((1, 1))
    e = np.eye(ne)

    def hinf():
        return slycot.ab13dd("C", "I", "N", "D", ne, 1, 1, ae, e, be, ce, de, 1e-10)

    t_h, (gpeak, fpeak) = median_time(hinf, max(1, repeats // 2), "ab13dd")
    return t_bt, t_h, gpeak, fpeak, hsv


def refined_sigma(a, b, c, d, ar, br, cr, dr, w):
    """sigma_max(G(jw) - Gr(jw)) with extended-precision residuals (see the module docs)."""
    ld = np.clongdouble

    def response(a, b, c, d):
        n = a.shape[0]
        m = 1j * w * np.eye(n) - a
        x = np.linalg.solve(m, b.astype(complex))
        xl = x.astype(ld)
        for _ in range(3):
            res = b.astype(ld) - m.astype(ld) @ xl
            xl = xl + np.linalg.solve(m, res.astype(complex)).astype(ld)
        return d.astype(ld) + c.astype(ld) @ xl

    e = response(a, b, c, d) - response(ar, br, cr, dr)
    return float(np.linalg.svd(e.astype(complex), compute_uv=False)[0])


def children_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def cauer_time(path, r, extra, repeats, label):
    cmd = [CAUER, "reduce", "--ss", path, "--order", str(r), "--json"] + extra
    ts = []
    cs = []
    out = None
    for _ in range(repeats):
        c0 = children_cpu()
        t0 = time.perf_counter()
        p = subprocess.run(cmd, capture_output=True, text=True)
        ts.append(time.perf_counter() - t0)
        cs.append(children_cpu() - c0)
        if p.returncode != 0:
            raise SystemExit(f"cauer failed: {p.stderr}")
        out = json.loads(p.stdout)
    CPU[label] = statistics.median(cs)
    return statistics.median(ts), out


def main():
    only = [int(x) for x in os.environ.get("SIZES", "50 200 400").split()]
    paths = [
        os.path.join(ROOT, "benches", "data", f"ss_n{n}.json")
        for n in (50, 200, 400)
        if n in only
    ]
    if "--generate" in sys.argv:
        n = int(sys.argv[sys.argv.index("--generate") + 1])
        outdir = os.path.join(ROOT, "target", "bench-data")
        os.makedirs(outdir, exist_ok=True)
        p = os.path.join(outdir, f"ss_n{n}.json")
        if not os.path.exists(p):
            with open(p, "w") as f:
                json.dump(generate(n, 1000 + n), f)
        paths.append(p)
    print("| n | AB09AD | AB13DD | AB09AD + AB13DD | cauer reduce --no-hinf | cauer reduce | "
          "ratio | error (cauer) | error (AB13DD, its Gr) | rel. diff, same G - Gr | "
          "cauer vs reference | AB13DD vs reference |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    cpu_rows = []
    for path in paths:
        d, (a, b, c, dd) = load(path)
        n = a.shape[0]
        r = d.get("r_for_balred", n // 4)
        reps = 9 if n <= 200 else 5 if n <= 400 else 3
        t_bt, t_h, gpeak, fpeak, _ = slycot_times(a, b, c, dd, r, reps)
        t_nh, _ = cauer_time(path, r, ["--no-hinf"], reps, "no_hinf")
        t_c, out = cauer_time(path, r, [], reps, "reduce")
        err = out["hinf_error"]["value"] if isinstance(out["hinf_error"], dict) else out["hinf_error"]
        # AB13DD on cauer's own error system, so that only the norm computations differ.
        import slycot

        ar, br, cr = (np.array(out[k], dtype=float) for k in "ABC")
        nr = ar.shape[0]
        ae = np.zeros((n + nr, n + nr))
        ae[:n, :n] = a
        ae[n:, n:] = ar
        be = np.vstack([b, br])
        ce = np.hstack([c, -cr])
        gpeak_same, fpeak_same = slycot.ab13dd("C", "I", "N", "D", n + nr, 1, 1, ae, np.eye(n + nr),
                                               be, ce, dd - np.array(out["D"], dtype=float), 1e-10)
        rel = abs(err - gpeak_same) / gpeak_same
        w_c = out["hinf_error"]["omega"]
        dr = np.array(out["D"], dtype=float)
        ref = max(
            refined_sigma(a, b, c, dd, ar, br, cr, dr, w)
            for w in (w_c, fpeak_same)
            if w is not None and np.isfinite(w)
        )
        rel_c = abs(err - ref) / ref
        rel_s = abs(gpeak_same - ref) / ref
        print(f"| {n} | {t_bt*1e3:.1f} ms | {t_h*1e3:.1f} ms | {(t_bt+t_h)*1e3:.1f} ms | "
              f"{t_nh*1e3:.1f} ms | {t_c*1e3:.1f} ms | {t_c/(t_bt+t_h):.2f} | {err:.12e} | "
              f"{gpeak:.12e} | {rel:.1e} | {rel_c:.1e} | {rel_s:.1e} |", flush=True)
        cpu_rows.append(
            f"| {n} | {CPU['ab09ad']*1e3:.1f} ms | {CPU['ab13dd']*1e3:.1f} ms | "
            f"{CPU['no_hinf']*1e3:.1f} ms | {CPU['reduce']*1e3:.1f} ms | "
            f"{CPU['reduce']/(CPU['ab09ad']+CPU['ab13dd']):.2f} | "
            f"{CPU['no_hinf']/CPU['ab09ad']:.2f} | {t_nh/t_bt:.2f} |"
        )
    print()
    print(f"CPU time (user + sys, medians), load average {os.getloadavg()[0]:.1f} at the end:")
    print("| n | AB09AD | AB13DD | cauer --no-hinf | cauer reduce | cauer / (AB09AD + AB13DD) | "
          "--no-hinf / AB09AD | the same, wall |")
    print("|---|---|---|---|---|---|---|---|")
    for row in cpu_rows:
        print(row)


if __name__ == "__main__":
    main()
