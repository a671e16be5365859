#!/usr/bin/env python3
"""cauer next to python-control, Lcapy and scikit-rf in one Python process, on the same inputs.

Run by hand (not in CI), in an environment with cauer and the other packages (never cauer's
dependencies):

    pip install ./python control cvxopt lcapy scikit-rf
    OPENBLAS_NUM_THREADS=1 python python/bench/side_by_side.py [passivity] [realize] [fit]

It prints Markdown tables (medians of repeated calls, wall and CPU time) with the load average
at the start of each section (the machine is shared; the CPU time swings less than the wall time):

- **passivity**: `cauer.passivity(f)` (exact positive-real test) against python-control's
  `ispassive(tf)` (an LMI solved by cvxopt) on positive-real functions of degree 2, 4 and 8 and
  on one that is not positive real; both verdicts are printed.
- **realize**: `cauer.realize(f, form=...)` (each network verified by recomputing its
  impedance) against Lcapy's `impedance(f).network(form)` for Foster I/II and Cauer I/II on an
  LC, an RC and an RLC impedance; a failure of either side is printed as the error.
- **fit**: `cauer.fit(w, z, unit="rad/s", order=N)` against scikit-rf's
  `VectorFitting.vector_fit` at the same order (`n_poles_real`, `n_poles_cmplx` as in
  `benches/fit_vs_skrf.py`) on the bench data of `benches/data/`, with both absolute rms errors
  (scikit-rf's `get_rms_error`, computed the same way for cauer); and the default calls
  (`cauer.fit(w, z, unit="rad/s")`, the lowest order reaching 1e-3 relative rms, against
  `VectorFitting.auto_fit`).
"""

import math
import os
import signal
import statistics
import sys
import time

import numpy as np

import cauer

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DATA = os.path.join(ROOT, "benches", "data")


def load():
    return "load average %.2f %.2f %.2f" % os.getloadavg()


def timed(f, repeats):
    """Medians (ms) of wall and CPU time of `f()`, and its last result."""
    wall, cpu, out = [], [], None
    for _ in range(repeats):
        c0, t0 = time.process_time(), time.perf_counter()
        out = f()
        wall.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    return statistics.median(wall) * 1e3, statistics.median(cpu) * 1e3, out


def ms(x):
    return f"{x:.3g}" if x < 10 else f"{x:,.0f}" if x >= 100 else f"{x:.1f}"


# ---------------------------------------------------------------------------------------------
# Passivity

PASSIVITY_CASES = [
    ("degree 2", [1, 1, 1], [1, 2, 1]),
    # The product of (s^2 + s + 1)/(s^2 + 2 s + 1)-like factors is not positive real in
    # general: these are sums of positive-real terms (positive real by construction).
    ("degree 4", None, None),
    ("degree 8", None, None),
    ("not PR, degree 2", [1, 0, 1], [1, 1, 4]),
]


def pr_sum(k):
    """sum_{i=1..k} (s + a_i)/(s^2 + b_i s + c_i) + 1 with a_i < b_i: positive real, degree 2k."""
    f = cauer.RationalFunction("1")
    for i in range(1, k + 1):
        f = f + cauer.RationalFunction(f"(s + {i})/(s^2 + {i + 1}*s + {i * i + 1})")
    return f


def bench_passivity():
    import control

    print(f"\n### Passivity ({load()}; python-control {control.__version__})\n")
    print("| function | cauer.passivity | verdict | CPU | control.ispassive | verdict | CPU | ratio (wall) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    for label, num, den in PASSIVITY_CASES:
        if num is None:
            f = pr_sum(2 if label == "degree 4" else 4)
        else:
            f = cauer.RationalFunction(num, den)
        n, d = f.to_numpy()
        g = control.tf(n, d)
        cauer.passivity(f)
        tw, tc, r = timed(lambda: cauer.passivity(f), 200)
        try:
            control.ispassive(g)
            cw, cc, v = timed(lambda: control.ispassive(g), 10)
            verdict = str(bool(v))
        except Exception as e:  # cvxopt missing or the LMI failed
            cw = cc = float("nan")
            verdict = f"error: {type(e).__name__}: {e}"[:80]
        print(f"| {label} | {ms(tw)} ms | {bool(r)} | {ms(tc)} ms | "
              f"{ms(cw)} ms | {verdict} | {ms(cc)} ms | {tw / cw:.3g} |")


# ---------------------------------------------------------------------------------------------
# Realization

REALIZE_CASES = [
    ("LC", "(s^2+1)*(s^2+3)/(s*(s^2+2))"),
    ("RC", "(s+2)*(s+4)/((s+1)*(s+3))"),
    ("RLC", "(2*s^3 + 2*s^2 + 2*s + 1)/(2*s^2 + 2*s + 1)"),
]
FORMS = [("foster1", "fosterI"), ("foster2", "fosterII"), ("cauer1", "cauerI"), ("cauer2", "cauerII")]


class Timeout(Exception):
    pass


def _timeout(signum, frame):
    raise Timeout("no result within 120 s")


def bench_realize():
    t0 = time.perf_counter()
    import lcapy

    t_import = time.perf_counter() - t0
    print(f"\n### Realization ({load()}; Lcapy {lcapy.__version__}, its import took {t_import:.1f} s)\n")
    print("| impedance | form | cauer.realize | CPU | elements | Lcapy network(form) | CPU | Lcapy's network | ratio (wall) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    s = lcapy.s
    for label, text in REALIZE_CASES:
        expr = lcapy.impedance(lcapy.expr(text.replace("^", "**")))
        for ours, theirs in FORMS:
            try:
                cauer.realize(text, form=ours)
                tw, tc, net = timed(lambda: cauer.realize(text, form=ours), 50)
                elems = " ".join(f"{e.kind}={e.value}" for e in net.elements)
            except cauer.CauerError as e:
                tw = tc = float("nan")
                elems = f"error: {e}"[:70]
            # Lcapy (sympy) can run for minutes on a form it cannot build: 120 s at most.
            signal.signal(signal.SIGALRM, _timeout)
            signal.alarm(120)
            try:
                lw, lc, ln = timed(lambda: expr.network(theirs), 3)
                lnet = str(ln)
            except Exception as e:
                lw = lc = float("nan")
                lnet = f"error: {type(e).__name__}: {e}"[:70]
            finally:
                signal.alarm(0)
            print(f"| {label} | {ours} | {ms(tw)} ms | {ms(tc)} ms | {elems} | {ms(lw)} ms | "
                  f"{ms(lc)} ms | {lnet} | {tw / lw:.2g} |")
    del s


# ---------------------------------------------------------------------------------------------
# Fitting


def read_csv(path):
    a = np.loadtxt(path, delimiter=",", skiprows=1)
    return a[:, 0], a[:, 1] + 1j * a[:, 2]


def fit_case(case):
    """(omega rad/s, values (N,) or (N, 2, 2), skrf Network, skrf parameter)."""
    import skrf

    if case == "ring_slot":
        nw = skrf.Network(os.path.join(DATA, "ring_slot.s2p"))
        return 2 * math.pi * nw.f, nw.s, nw, "s"
    w, z = read_csv(os.path.join(DATA, case + ".csv"))
    freq = skrf.Frequency.from_f(w / (2 * math.pi), unit="hz")
    return w, z, skrf.Network(frequency=freq, z=z.reshape(-1, 1, 1), z0=1.0), "z"


def abs_rms(model_values, values):
    """scikit-rf's get_rms_error: the rms of |H_fit - H| over every entry and frequency."""
    d = np.asarray(model_values) - np.asarray(values)
    return float(np.sqrt(np.mean(np.abs(d) ** 2)))


def cauer_values(f, w, ports):
    """The fitted model's response at w, from its to_dict() pole-residue form."""
    doc = f.to_dict()
    model = doc["model"]
    s = 1j * np.asarray(w)
    poles = [complex(p["re"], p["im"]) if isinstance(p, dict) else complex(*p) for p in model["poles"]]
    out = []
    for e in model["entries"]:
        h = np.full(s.shape, complex(e.get("d", 0.0)))
        h = h + complex(e.get("e", 0.0)) * s
        for p, r in zip(poles, e["residues"]):
            r = complex(r["re"], r["im"]) if isinstance(r, dict) else complex(*r)
            h = h + r / (s - p)
        out.append(h)
    out = np.array(out).T
    return out.reshape(len(w), ports, ports) if ports > 1 else out[:, 0]


FIT_CASES = [("ring_slot", 2, 2), ("za_clean", 4, 0), ("za_noisy", 4, 0), ("simple6", 2, 2)]


def bench_fit():
    import skrf
    from skrf.vectorFitting import VectorFitting

    print(f"\n### Vector fitting ({load()}; scikit-rf {skrf.__version__})\n")
    print("| data | order | cauer.fit | CPU | abs. rms | VectorFitting.vector_fit | CPU | abs. rms | cauer / scikit-rf (wall) | (CPU) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for case, real, pairs in FIT_CASES:
        w, z, nw, param = fit_case(case)
        order = real + 2 * pairs
        kwargs = dict(n_poles_real=real, n_poles_cmplx=pairs, init_pole_spacing="lin",
                      parameter_type=param, fit_constant=True, fit_proportional=False)

        def sk():
            vf = VectorFitting(nw)
            vf.vector_fit(**kwargs)
            return vf

        sk()
        sw, sc, vf = timed(sk, 20)
        s_rms = float(vf.get_rms_error(parameter_type=param))
        par = "s" if case == "ring_slot" else "z"
        ca = lambda: cauer.fit(w, z, unit="rad/s", order=order, parameter=par)
        ca()
        cw, cc, f = timed(ca, 50)
        try:
            c_rms = float(f.to_dict()["rms_abs_error"])
        except (KeyError, TypeError):
            c_rms = float("nan")
        print(f"| {case} | {order} | {ms(cw)} ms | {ms(cc)} ms | {c_rms:.3g} | {ms(sw)} ms | "
              f"{ms(sc)} ms | {s_rms:.3g} | {cw / sw:.3f} | {cc / sc:.3f} |")
    print()
    print("| data | default cauer.fit (tol 1e-3) | CPU | order | abs. rms | VectorFitting.auto_fit | CPU | order | abs. rms | ratio (wall) | (CPU) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for case, _, _ in FIT_CASES:
        w, z, nw, param = fit_case(case)
        par = "s" if case == "ring_slot" else "z"

        def ska():
            vf = VectorFitting(nw)
            vf.auto_fit(parameter_type=param)
            return vf

        try:
            ska()
            sw, sc, vf = timed(ska, 5)
            s_rms = float(vf.get_rms_error(parameter_type=param))
            s_order = int(np.sum(vf.poles.imag == 0) + 2 * np.sum(vf.poles.imag != 0))
        except Exception as e:
            sw = sc = s_rms = float("nan")
            s_order = f"error: {e}"[:40]
        ca = lambda: cauer.fit(w, z, unit="rad/s", parameter=par)
        try:
            ca()
            cw, cc, f = timed(ca, 10)
            c_rms = float(f.to_dict()["rms_abs_error"])
            c_order = f.order
        except cauer.CauerError as e:
            cw = cc = c_rms = float("nan")
            c_order = f"error: {e}"[:40]
        print(f"| {case} | {ms(cw)} ms | {ms(cc)} ms | {c_order} | {c_rms:.3g} | {ms(sw)} ms | "
              f"{ms(sc)} ms | {s_order} | {s_rms:.3g} | {cw / sw:.3f} | {cc / sc:.3f} |")


if __name__ == "__main__":
    what = sys.argv[1:] or ["passivity", "realize", "fit"]
    print(f"cauer side by side, {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, "
          f"numpy {np.__version__}, {load()}")
    for w in what:
        {"passivity": bench_passivity, "realize": bench_realize, "fit": bench_fit}[w]()
