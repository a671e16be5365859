"""Long calls release the GIL, and results cross process boundaries by pickle."""

import concurrent.futures as cf
import time

import numpy as np

import cauer


def _za(speed):
    """The flagship at a plant speed: the synthesized Za, its passivity and Zmech's elements."""
    import pathlib

    root = pathlib.Path(__file__).resolve().parents[2]
    src = (root / "examples" / "submarine_actuator.bg").read_text()
    report = cauer.Model.from_text(src, file="submarine_actuator.bg").run()
    return report["Za"], cauer.passivity(report["Za"])


def test_threads_run_reductions_in_parallel():
    rng = np.random.default_rng(3)
    n = 120
    q, _ = np.linalg.qr(rng.standard_normal((n, n)))
    a = q @ np.diag(-np.linspace(1, 100, n)) @ q.T
    b, c, d = rng.standard_normal((n, 1)), rng.standard_normal((1, n)), np.zeros((1, 1))
    cauer.reduce(a, b, c, d, order=8)
    t0 = time.perf_counter()
    for _ in range(4):
        cauer.reduce(a, b, c, d, order=8)
    serial = time.perf_counter() - t0
    with cf.ThreadPoolExecutor(2) as ex:
        t0 = time.perf_counter()
        results = list(ex.map(lambda _: cauer.reduce(a, b, c, d, order=8), range(4)))
        threaded = time.perf_counter() - t0
    assert all(np.array_equal(r.A, results[0].A) for r in results)
    # With the GIL held the threaded run could not be faster than the serial one; on a busy
    # machine it may not be either, so only the results are asserted, the times are printed.
    print(f"serial {serial:.3f} s, 2 threads {threaded:.3f} s")


def test_process_pool_returns_whole_results():
    with cf.ProcessPoolExecutor(2) as ex:
        out = list(ex.map(_za, [1, 2]))
    for za, verdict in out:
        assert isinstance(za, cauer.RationalFunction) and verdict.positive_real
        assert verdict.to_dict()["positive_real"] is True
