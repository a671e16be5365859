"""Reduction on numpy arrays and functions, and vector fitting, against the CLI."""

import json
import pickle

import numpy as np
import pytest

import cauer
from cauer import RationalFunction as RF


def random_stable(n, m, p, seed=1):
    rng = np.random.default_rng(seed)
    q, _ = np.linalg.qr(rng.standard_normal((n, n)))
    a = q @ np.diag(-np.linspace(0.5, 50.0, n)) @ q.T
    return a, rng.standard_normal((n, m)), rng.standard_normal((p, n)), rng.standard_normal((p, m))


def test_reduce_state_space_equals_cli(cli, tmp_path):
    a, b, c, d = random_stable(12, 2, 3)
    r = cauer.reduce(a, b, c, d, order=4)
    assert r.A.shape == (4, 4) and r.B.shape == (4, 2) and r.C.shape == (3, 4)
    assert r.hsv.shape == (12,) and np.all(np.diff(r.hsv) <= 0)
    assert r.hinf_error <= r.error_bound * (1 + 1e-9)
    f = tmp_path / "sys.json"
    f.write_text(json.dumps({"A": a.tolist(), "B": b.tolist(), "C": c.tolist(), "D": d.tolist()}))
    assert r.to_dict() == cli("reduce", "--ss", str(f), "--order", "4")


def test_measure_false_skips_the_measurements():
    a, b, c, d = random_stable(10, 1, 1)
    r = cauer.reduce(a, b, c, d, order=3, measure=False)
    assert r.hinf_error is None and r.positive_real is None
    full = cauer.reduce(a, b, c, d, order=3)
    assert np.allclose(r.A, full.A) and full.hinf_error is not None


def test_non_contiguous_and_integer_arrays():
    a, b, c, d = random_stable(8, 1, 1)
    big = np.zeros((16, 16))
    big[::2, ::2] = a
    r1 = cauer.reduce(big[::2, ::2], b, c, d, order=2)
    r2 = cauer.reduce(np.ascontiguousarray(a), b, c, d, order=2)
    assert np.array_equal(r1.A, r2.A)
    r = cauer.reduce(np.diag([-1, -2, -3]), [[1], [1], [1]], [[1, 1, 1]], 0, order=1)
    assert r.order == 1


def test_reduce_function_equals_cli(cli):
    g = "(s^2+3*s+1)/(s^3+4*s^2+5*s+2)"
    r = cauer.reduce(g, order=2)
    assert r.to_dict() == cli("reduce", g, "--order", "2")
    f = r.function()
    assert f.degree == (1, 2) or f.degree[1] == 2


def test_reduce_errors():
    with pytest.raises(cauer.ReductionError) as e:
        cauer.reduce(np.array([[1.0]]), [[1.0]], [[1.0]], [[0.0]], order=1)
    assert "stable_part" in str(e.value)
    with pytest.raises(cauer.CauerError):
        cauer.reduce(np.eye(3), np.ones((2, 1)), np.ones((1, 3)), order=1)
    with pytest.raises(cauer.CauerError):
        cauer.reduce(np.full((2, 2), np.nan), np.ones((2, 1)), np.ones((1, 2)), order=1)
    with pytest.raises(cauer.CauerError):
        cauer.reduce(-np.eye(2), np.ones((2, 1)), np.ones((1, 2)), order=1, method="magic")


def test_reduction_pickles():
    a, b, c, d = random_stable(6, 1, 1)
    r = cauer.reduce(a, b, c, d, order=2)
    q = pickle.loads(pickle.dumps(r))
    assert q.to_dict() == r.to_dict()
    assert np.array_equal(q.A, r.A) and np.array_equal(q.hsv, r.hsv)
    assert q.hinf_error == r.hinf_error


def strut():
    from pathlib import Path

    path = Path(__file__).resolve().parents[2] / "examples" / "fit_strut" / "strut.csv"
    rows = [l.split(",") for l in path.read_text().splitlines() if l and l[0].isdigit()]
    w = np.array([float(r[0]) for r in rows])
    z = np.array([complex(float(r[1]), float(r[2])) for r in rows])
    return w, z


def test_fit_equals_cli(cli):
    w, z = strut()
    f = cauer.fit(w, z, unit="rad/s", tol=0.02, passive=True, realize="auto", domain="translational")
    doc = cli("fit", "examples/fit_strut/strut.csv", "--tol", "0.02", "--passive",
              "--realize", "auto", "--domain", "translational")
    assert f.to_dict() == doc
    assert f.passive and f.rms_error <= 0.02
    assert f.network is not None and len(f.network) >= 1
    assert f.function().degree[1] == f.order


class Measured:
    """What scikit-rf's Network looks like to cauer: f in Hz, z of shape (N, 1, 1)."""

    def __init__(self, w, z):
        self.f = w / (2 * np.pi)
        self.z = z.reshape(-1, 1, 1)


def test_fit_of_an_object_with_f_and_z():
    w, z = strut()
    f = cauer.fit(Measured(w, z), tol=0.02)
    assert f.rms_error <= 0.02
    g = pickle.loads(pickle.dumps(f))
    assert g.to_dict() == f.to_dict() and g.to_svg() == f.to_svg()


def test_fit_errors():
    with pytest.raises(cauer.CauerError):
        cauer.fit([1, 2, 3], [1, 2])
    with pytest.raises(cauer.FitError):
        cauer.fit([3.0, 2.0, 1.0], [1.0, 1.0, 1.0], order=1)


def test_sparse_route_equals_cli(cli, tmp_path):
    sparse = pytest.importorskip("scipy.sparse")
    n = 60
    main = -np.linspace(1.0, 30.0, n)
    a = sparse.diags([main, np.full(n - 1, 0.3), np.full(n - 1, -0.3)], [0, 1, -1], format="csr")
    rng = np.random.default_rng(5)
    b, c, d = rng.standard_normal((n, 1)), rng.standard_normal((1, n)), np.zeros((1, 1))
    r = cauer.reduce(a, b, c, d, order=6)
    assert r.to_dict()["route"] == "sparse-lradi" and r.A.shape == (6, 6)
    coo = a.tocoo()
    f = tmp_path / "sparse.json"
    f.write_text(json.dumps({
        "A": {"n": n, "triplets": [[int(i), int(j), float(v)] for i, j, v in zip(coo.row, coo.col, coo.data)]},
        "B": b.tolist(), "C": c.tolist(), "D": d.tolist(),
    }))
    assert r.to_dict() == cli("reduce", "--ss", str(f), "--order", "6")
    dense = cauer.reduce(a, b, c, d, order=6, dense=True)
    assert np.allclose(dense.hsv[:6], r.hsv[:6], rtol=1e-6)
    q = pickle.loads(pickle.dumps(r))
    assert np.array_equal(q.A, r.A)
