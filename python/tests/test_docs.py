"""Every ```python block of docs/python.md runs, in order, in one namespace (as the cells of a
notebook), from the repository root.

The blocks are API sketches that name their inputs (`A`, `sympy_expr`, `freqs_hz`, ...); the
prelude below defines those names with small inputs of the kind each line expects, so a renamed
function, a changed signature or a result attribute that no longer exists fails here."""

import math
import os
import pathlib
import re

import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
DOC = ROOT / "docs" / "python.md"


def python_blocks():
    text = DOC.read_text()
    return re.findall(r"^```python\n(.*?)^```", text, flags=re.S | re.M)


class FakeNetwork:
    """What scikit-rf's Network looks like to cauer.fit: `f` in Hz and `z` of shape (N, 1, 1)."""

    def __init__(self, f, z):
        self.f = f
        self.z = z.reshape(-1, 1, 1)


def prelude():
    import cauer

    sympy = pytest.importorskip("sympy")
    control = pytest.importorskip("control")
    s = sympy.Symbol("s")
    # A stable system of order 12 (a chain of damped modes) for the reduction lines.
    rng = np.random.default_rng(12)
    n = 12
    a = np.diag(-np.linspace(0.5, 6.0, n)) + np.diag(0.3 * np.ones(n - 1), 1)
    b = rng.standard_normal((n, 1))
    c = rng.standard_normal((1, n))
    d = np.zeros((1, 1))
    # Samples of the flagship's Za (benches/data/za_clean.csv, rad/s) for the fitting lines.
    data = np.loadtxt(ROOT / "benches" / "data" / "za_clean.csv", delimiter=",", skiprows=1)
    w = data[:, 0]
    z_values = data[:, 1] + 1j * data[:, 2]
    return {
        "__name__": "docs_python",
        "cauer": cauer,
        "np": np,
        "sympy_expr": (s**2 + 1) / (s * (s + 2)),
        "control": control,
        "A": a,
        "B": b,
        "C": c,
        "D": d,
        "control_statespace": control.ss(a, b, c, d),
        "w": w,
        "freqs_hz": w / (2 * math.pi),
        "z_values": z_values,
        "skrf_network": FakeNetwork(w / (2 * math.pi), z_values),
        "text": (ROOT / "examples" / "submarine_actuator.bg").read_text(),
    }


def test_the_python_blocks_of_docs_python_md_run(monkeypatch, capsys):
    blocks = python_blocks()
    assert len(blocks) >= 7, "docs/python.md lost its Python blocks"
    namespace = prelude()
    monkeypatch.chdir(ROOT)
    ran_sweep = False
    for i, block in enumerate(blocks):
        if "LocalCluster" in block:
            try:
                import dask.distributed  # noqa: F401
            except ImportError:
                continue  # python/ci.sh installs it; test_sweep.py runs the same sweep
            ran_sweep = True
        try:
            exec(compile(block, f"docs/python.md, python block {i + 1}", "exec"), namespace)
        except Exception as e:  # the block's text in the failure, not only its line number
            raise AssertionError(f"python block {i + 1} of docs/python.md failed:\n{block}") from e
    out = capsys.readouterr().out
    # The sweep prints one line a speed, each positive real.
    if ran_sweep:
        assert len([l for l in out.splitlines() if re.match(r"^(2|4|6|8|10|12) True ", l)]) == 6, out
