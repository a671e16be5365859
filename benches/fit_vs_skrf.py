#!/usr/bin/env python3
"""Vector fitting side by side: cauer against scikit-rf on the same data, at the same order.

Run from the repository root after `pip install scikit-rf` (for this script only; it is never a
dependency of cauer):

    cargo build --release --example fit_timing
    python3 benches/fit_vs_skrf.py

Cases (the data files are in benches/data/, written by this script when missing):
- ring_slot: scikit-rf's bundled two-port (201 points), 2 real + 2 complex starting poles.
- za_clean: the flagship's Za(jw) (benches/data/flagship_za.json), 200 points, 1e-2..1e2 rad/s,
  4 real starting poles.
- za_noisy: the same with 1 % complex noise (fixed seed).
- simple6: a rational function with six simple poles (two real, two pairs), noiseless: the poles
  recovered by both tools are compared with the true ones (relative error).

Both tools fit with uniform weights and a constant term, as scikit-rf's defaults do; the error is
the absolute rms over every entry and frequency (scikit-rf's `get_rms_error`), computed the same
way for both. Times are the mean over repeated fits, the fit alone (no file reading, no passivity
test) on both sides.
"""

import json
import math
import os
import subprocess
import sys
import time

import numpy as np
import skrf
from skrf.vectorFitting import VectorFitting

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "benches", "data")
EXE = os.path.join(ROOT, "target", "release", "examples", "fit_timing")
if "CARGO_TARGET_DIR" in os.environ:
    EXE = os.path.join(os.environ["CARGO_TARGET_DIR"], "release", "examples", "fit_timing")
# FIT_TIMING_EXE points at another build of the example (for instance the dev profile's).
EXE = os.environ.get("FIT_TIMING_EXE", EXE)


def write_csv(path, w, z):
    with open(path, "w") as f:
        f.write("w,re,im\n")
        for wk, zk in zip(w, z):
            f.write(f"{float(wk)!r},{float(zk.real)!r},{float(zk.imag)!r}\n")


def za_samples(noise):
    spec = json.load(open(os.path.join(DATA, "flagship_za.json")))
    w = np.logspace(-2, 2, 200)
    s = 1j * w
    z = np.polyval(spec["num"], s) / np.polyval(spec["den"], s)
    if noise:
        rng = np.random.default_rng(20261215)
        z = z * (1 + 0.01 / math.sqrt(2) * (rng.standard_normal(200) + 1j * rng.standard_normal(200)))
    return w, z


SIMPLE_POLES = [-0.5, -30.0, complex(-2.0, 15.0), complex(-0.8, 3.0)]


def simple6_samples():
    w = np.logspace(-1, 3, 200)
    s = 1j * w
    res = [1.5, 40.0, complex(3.0, -2.0), complex(0.5, 1.0)]
    z = np.full_like(s, 0.3)
    for p, r in zip(SIMPLE_POLES, res):
        z = z + r / (s - p)
        if isinstance(p, complex):
            z = z + np.conj(r) / (s - np.conj(p))
    return w, z


def ensure_data():
    os.makedirs(DATA, exist_ok=True)
    ring = os.path.join(DATA, "ring_slot.s2p")
    if not os.path.exists(ring):
        skrf.data.ring_slot.write_touchstone(os.path.join(DATA, "ring_slot"))
    for name, (w, z) in [
        ("za_clean.csv", za_samples(False)),
        ("za_noisy.csv", za_samples(True)),
        ("simple6.csv", simple6_samples()),
    ]:
        path = os.path.join(DATA, name)
        if not os.path.exists(path):
            write_csv(path, w, z)


def read_csv(path):
    a = np.loadtxt(path, delimiter=",", skiprows=1)
    return a[:, 0], a[:, 1] + 1j * a[:, 2]


def skrf_network(case):
    if case == "ring_slot":
        return skrf.Network(os.path.join(DATA, "ring_slot.s2p")), "s"
    w, z = read_csv(os.path.join(DATA, case + ".csv"))
    freq = skrf.Frequency.from_f(w / (2 * math.pi), unit="hz")
    return skrf.Network(frequency=freq, z=z.reshape(-1, 1, 1), z0=1.0), "z"


def skrf_fit(case, real, pairs, repeats):
    nw, param = skrf_network(case)
    vf = VectorFitting(nw)
    kwargs = dict(n_poles_real=real, n_poles_cmplx=pairs, init_pole_spacing="lin",
                  parameter_type=param, fit_constant=True, fit_proportional=False)
    vf.vector_fit(**kwargs)
    t0 = time.perf_counter()
    for _ in range(repeats):
        vf = VectorFitting(nw)
        vf.vector_fit(**kwargs)
    seconds = (time.perf_counter() - t0) / repeats
    rms = vf.get_rms_error(parameter_type=param)
    poles = []
    for p in vf.poles:
        poles.append(complex(p))
        if p.imag != 0:
            poles.append(complex(p).conjugate())
    # scikit-rf normalizes nothing: its poles are in rad/s.
    return seconds, float(rms), poles


def cauer_fit(case, real, pairs, repeats):
    path = os.path.join(DATA, case + (".s2p" if case == "ring_slot" else ".csv"))
    out = subprocess.run([EXE, path, str(real), str(pairs), str(repeats)], check=True,
                         capture_output=True, text=True).stdout
    r = json.loads(out)
    return r["seconds"], r["rms_abs_error"], [complex(a, b) for a, b in r["poles"]]


def pole_error(found, true):
    true_all = []
    for p in true:
        true_all.append(complex(p))
        if isinstance(p, complex) and p.imag != 0:
            true_all.append(complex(p).conjugate())
    worst = 0.0
    for t in true_all:
        worst = max(worst, min(abs(f - t) / abs(t) for f in found))
    return worst


def main():
    ensure_data()
    if not os.path.exists(EXE):
        sys.exit(f"build the timing example first: cargo build --release --example fit_timing ({EXE})")
    cases = [("ring_slot", 2, 2, 50), ("za_clean", 4, 0, 100), ("za_noisy", 4, 0, 100),
             ("simple6", 2, 2, 100)]
    print(f"scikit-rf {skrf.__version__}, numpy {np.__version__}")
    print(f"{'case':<10} {'order':>5} {'skrf ms':>9} {'cauer ms':>9} {'ratio':>7} "
          f"{'skrf rms':>10} {'cauer rms':>10}")
    results = {}
    for case, real, pairs, repeats in cases:
        ts, es, ps = skrf_fit(case, real, pairs, repeats)
        tc, ec, pc = cauer_fit(case, real, pairs, repeats * 10)
        results[case] = dict(skrf_ms=ts * 1e3, cauer_ms=tc * 1e3, skrf_rms=es, cauer_rms=ec)
        print(f"{case:<10} {real + 2 * pairs:>5} {ts * 1e3:>9.3f} {tc * 1e3:>9.4f} "
              f"{ts / tc:>6.0f}x {es:>10.3e} {ec:>10.3e}")
        if case == "simple6":
            results[case]["skrf_pole_error"] = pole_error(ps, SIMPLE_POLES)
            results[case]["cauer_pole_error"] = pole_error(pc, SIMPLE_POLES)
            print(f"{'':<10} largest relative pole error: scikit-rf "
                  f"{results[case]['skrf_pole_error']:.2e}, cauer {results[case]['cauer_pole_error']:.2e}")
        if case.startswith("za"):
            print(f"{'':<10} poles cauer: " + ", ".join(f"{p.real:.4f}{p.imag:+.4f}j" for p in pc))
            print(f"{'':<10} poles skrf:  " + ", ".join(f"{p.real:.4f}{p.imag:+.4f}j" for p in ps))
    print(json.dumps(results))


if __name__ == "__main__":
    main()
