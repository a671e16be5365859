#!/usr/bin/env python3
"""The largest Hankel singular value of `cauer.reduce` against SLICOT's AB09AD and scipy's
Bartels-Stewart Gramians, on the bench system of order 800 in real modal coordinates.

Run by hand (docs/benchmarks.md, "The n = 800 measured-error disagreement"):

    pip install ./python slycot scipy
    OPENBLAS_NUM_THREADS=1 python python/bench/hsv_accuracy.py [K...]

The system is `generate(800, 800)` of `benches/reduce_vs_slycot.py` (the n = 800 system of
`python/bench/reduce_vs_slycot.py`); `numpy.linalg.eig` of its `A` gives the real modal form
(`A` block diagonal with 1x1 and 2x2 eigenvalue blocks, whose real Schur form is exact), and its
leading K states (default 100 201 400; a 2x2 block is never split) are a stable system. For each
it prints sigma_1 from scipy (`solve_continuous_lyapunov`, eigenvalues of `P Q`), from AB09AD and
from `cauer.reduce` on the modal arrays and on the same system in random orthogonal coordinates.
On 2026-12-22 AB09AD agreed with scipy to 12 digits and cauer was 2e-8 off in modal coordinates.
"""

import importlib.util
import os
import sys

import numpy as np
import scipy.linalg as sl

import cauer

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def bench_system(n=800):
    spec = importlib.util.spec_from_file_location(
        "reduce_vs_slycot_process", os.path.join(ROOT, "benches", "reduce_vs_slycot.py")
    )
    m = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(m)
    d = m.generate(n, n)
    return [np.array(d[k], dtype=float) for k in "ABC"]


def modal(a, b, c):
    """The real modal form (L, V^-1 b, c V) with L block diagonal."""
    n = a.shape[0]
    lam, v = np.linalg.eig(a)
    used = np.zeros(n, bool)
    cols, blocks = [], []
    for i in range(n):
        if used[i]:
            continue
        if lam[i].imag == 0:
            cols.append(v[:, i].real)
            blocks.append(np.array([[lam[i].real]]))
            used[i] = True
            continue
        j = next(j for j in range(n) if not used[j] and j != i
                 and abs(lam[j] - np.conj(lam[i])) <= 1e-8 * abs(lam[i]))
        k = i if lam[i].imag > 0 else j
        x, l = v[:, k], lam[k]
        cols += [x.real, x.imag]
        blocks.append(np.array([[l.real, l.imag], [-l.imag, l.real]]))
        used[i] = used[j] = True
    vr = np.array(cols).T
    return sl.block_diag(*blocks), np.linalg.solve(vr, b), c @ vr


def sigma1(a, b, c):
    p = sl.solve_continuous_lyapunov(a, -b @ b.T)
    q = sl.solve_continuous_lyapunov(a.T, -c.T @ c)
    return float(np.sqrt(np.max(np.linalg.eigvals(p @ q).real)))


def main(sizes):
    import slycot

    a, b, c = modal(*bench_system())
    print("| states | scipy sigma_1 | AB09AD | cauer (modal) | rel. error | cauer (rotated) | rel. error |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for k in sizes:
        while k < a.shape[0] and a[k, k - 1] != 0:
            k += 1
        ak, bk, ck = a[:k, :k].copy(), b[:k].copy(), c[:, :k].copy()
        ref = sigma1(ak, bk, ck)
        hsv = slycot.ab09ad("C", "B", "N", k, 1, 1, ak.copy(order="F"), bk.copy(order="F"),
                            ck.copy(order="F"), nr=k // 4, tol=0.0)[4]
        d = np.zeros((1, 1))
        mod = cauer.reduce(ak, bk, ck, d, order=k // 4, measure=False).hsv[0]
        q, _ = np.linalg.qr(np.random.default_rng(1).standard_normal((k, k)))
        rot = cauer.reduce(q @ ak @ q.T, q @ bk, ck @ q.T, d, order=k // 4, measure=False).hsv[0]
        print(f"| {k} | {ref:.12f} | {hsv[0]:.12f} | {mod:.12f} | {abs(mod - ref) / ref:.1e} | "
              f"{rot:.12f} | {abs(rot - ref) / ref:.1e} |", flush=True)


if __name__ == "__main__":
    main([int(x) for x in sys.argv[1:]] or [100, 201, 400])
