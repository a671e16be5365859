"""The parameter sweep of docs/python.md on Dask's distributed scheduler (a local cluster of 2
worker processes on the loopback interface): the flagship's plant speed from 2 to 12 m/s."""

import pathlib

import numpy as np
import pytest

import cauer

ROOT = pathlib.Path(__file__).resolve().parents[2]


def test_speed_sweep_on_a_local_cluster():
    distributed = pytest.importorskip("dask.distributed")
    source = (ROOT / "examples" / "submarine_actuator.bg").read_text()
    assert "speed = 8" in source

    def at_speed(speed):
        import numpy as np

        import cauer

        report = cauer.Model.from_text(source.replace("speed = 8", f"speed = {speed}")).run()
        za = report["Za"]
        margin = float(np.min(za.response(np.logspace(-3, 3, 200)).real))
        return speed, za, cauer.passivity(za), margin, report.network("Zmech")

    speeds = [2, 4, 6, 8, 10, 12]
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
        dashboard_address=None,
    ) as cluster, distributed.Client(cluster) as client:
        results = client.gather(client.map(at_speed, speeds))
    assert [r[0] for r in results] == speeds
    local = at_speed(8)
    for speed, za, verdict, margin, zmech in results:
        assert isinstance(za, cauer.RationalFunction) and za.degree[1] == 4
        assert verdict and margin > 0
        assert len(zmech.elements) > 0 and zmech.verified
        if speed == 8:
            assert za == local[1] and zmech.to_dict() == local[4].to_dict()
