#!/usr/bin/env python3
"""Sparse balanced truncation of the RC line: `cauer reduce` (low-rank ADI) against pyMOR.

pyMOR is a Python package used here only for the comparison (install it for this script only:
`/tmp/venv/bin/pip install pymor`). Run from the repository root after `cargo build --release`:

    OPENBLAS_NUM_THREADS=1 /tmp/venv/bin/python benches/sparse_vs_pymor.py [n ...]

The RC line (cauer's `reduction::sparse::rc_line`): n nodes, unit capacitors to ground, unit
resistors between neighbours and from the last node to ground; current in and voltage out at
node 0, so A is minus the tridiagonal conductance matrix, B = e_0, C = e_0^T, D = 0. The script
writes A as a Matrix Market file and a `--ss` JSON naming it into `target/bench-data/`, then
reports the median wall time of
- `cauer reduce --ss rc_n.json --order 20 --json` (a process: reading, ADI, truncation, output);
- pyMOR's `BTReductor(LTIModel.from_matrices(A, B, C)).reduce(20)` in process (after the import
  and the model set-up, which favours pyMOR),
the peak resident memory of the cauer process, and the largest relative difference of the Hankel
singular values above 1e-8 of the largest.
"""

import json
import os
import resource
import statistics
import subprocess
import sys
import time

import numpy as np
import scipy.sparse as sps

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CAUER = os.path.join(ROOT, "target", "release", "cauer")
OUT = os.path.join(ROOT, "target", "bench-data")


def rc_line(n):
    deg = np.full(n, 2.0)
    deg[0] = 1.0 if n > 1 else 1.0
    deg[-1] = 2.0 if n > 1 else 1.0
    off = np.ones(n - 1)
    a = sps.diags([off, -deg, off], [-1, 0, 1], format="csc")
    b = np.zeros((n, 1))
    b[0, 0] = 1.0
    return a, b, b.T.copy()


def write_files(n, a):
    os.makedirs(OUT, exist_ok=True)
    mtx = os.path.join(OUT, f"rc_n{n}.mtx")
    coo = a.tocoo()
    with open(mtx, "w") as f:
        f.write("%%MatrixMarket matrix coordinate real general\n")
        f.write(f"{n} {n} {coo.nnz}\n")
        for i, j, v in zip(coo.row, coo.col, coo.data):
            f.write(f"{i + 1} {j + 1} {float(v)!r}\n")
    js = os.path.join(OUT, f"rc_n{n}.json")
    b = [[1.0]] + [[0.0]] * (n - 1)
    c = [[1.0] + [0.0] * (n - 1)]
    with open(js, "w") as f:
        json.dump({"A": os.path.basename(mtx), "B": b, "C": c, "D": [[0.0]]}, f)
    return js


def cauer_run(js, r, repeats):
    ts, out, rss = [], None, 0
    for _ in range(repeats):
        t0 = time.perf_counter()
        p = subprocess.run(
            ["/usr/bin/time", "-f", "%M", CAUER, "reduce", "--ss", js, "--order", str(r), "--json"],
            capture_output=True,
            text=True,
        )
        ts.append(time.perf_counter() - t0)
        if p.returncode != 0:
            raise SystemExit(f"cauer failed: {p.stderr}")
        rss = max(rss, int(p.stderr.strip().splitlines()[-1]))
        out = json.loads(p.stdout)
    return statistics.median(ts), out, rss


def pymor_run(a, b, c, r, repeats):
    from pymor.models.iosys import LTIModel
    from pymor.reductors.bt import BTReductor

    fom = LTIModel.from_matrices(a, b, c)
    ts, hsv = [], None
    for _ in range(repeats):
        fom = LTIModel.from_matrices(a, b, c)
        t0 = time.perf_counter()
        red = BTReductor(fom)
        red.reduce(r)
        ts.append(time.perf_counter() - t0)
        hsv = fom.hsv()
    return statistics.median(ts), hsv


def main():
    sizes = [int(x) for x in sys.argv[1:]] or [1000, 10000, 100000]
    r = 20
    print("| n | cauer reduce (process) | peak RSS | pyMOR BTReductor.reduce | speed-up | max rel. HSV diff (> 1e-8 sigma_1) | ADI steps |")
    print("|---|---|---|---|---|---|---|")
    for n in sizes:
        a, b, c = rc_line(n)
        js = write_files(n, a)
        reps = 5 if n <= 10000 else 3
        t_c, out, rss = cauer_run(js, r, reps)
        t_p, hsv_p = pymor_run(a, b, c, r, 3 if n <= 10000 else 1)
        hsv_c = np.array(out["hsv"])
        k = int(np.sum(hsv_p > 1e-8 * hsv_p[0]))
        k = min(k, len(hsv_c))
        diff = np.max(np.abs(hsv_c[:k] - hsv_p[:k]) / hsv_p[:k])
        steps = "/".join(str(x["steps"]) for x in out["adi"])
        print(f"| {n} | {t_c:.3f} s | {rss / 1024:.0f} MB | {t_p:.3f} s | {t_p / t_c:.1f}x | {diff:.1e} ({k} values) | {steps} |", flush=True)


if __name__ == "__main__":
    main()
