"""Fluctuation ensembles (local == Dask for the same seeds) and the results report."""
import json

import numpy as np
import pytest

from symtop_gen.analysis import fluctuations as FL

CFG = FL.FluctuationConfig(n_members=3, days=0.25, seed=7)


@pytest.fixture(scope="module")
def local():
    return FL.run(cfg=CFG, sources=("both", "wind"))


def test_local_ensemble_sane(local):
    for s, v in local.stats.items():
        assert np.all(v.status == 0)
        assert v.attitude.shape == (3, local.t.size) and np.all(v.attitude[:, 0] == 0)
        assert np.all(np.isfinite(v.timing))
        assert 0 < v.rms_attitude() < 1e-3 and 0 < v.rms_timing() < 1.0
        a, tm = v.over_time()
        assert np.all(a["p5"] <= a["p95"])
    # members differ (different seeds), sources share seeds
    assert not np.array_equal(local.stats["both"].attitude[0], local.stats["both"].attitude[1])


def test_dask_equals_local(local):
    distributed = pytest.importorskip("dask.distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=False,
                                  dashboard_address=None) as cl, distributed.Client(cl) as c:
        d = FL.run(cfg=CFG, sources=("both", "wind"), runner="dask", client=c, chunk=2)
    for s in local.stats:
        np.testing.assert_array_equal(d.stats[s].attitude, local.stats[s].attitude)
        np.testing.assert_array_equal(d.stats[s].timing, local.stats[s].timing)
        np.testing.assert_array_equal(d.stats[s].status, local.stats[s].status)


def test_seeds_and_validation():
    assert FL.member_seeds(7, 0) == FL.member_seeds(7, 0) != FL.member_seeds(7, 1)
    with pytest.raises(ValueError, match="n_members"):
        FL.FluctuationConfig(n_members=0).check()
    with pytest.raises(ValueError, match="dt_sample"):
        FL.FluctuationConfig(dt_sample=400.0).check()
    with pytest.raises(ValueError, match="sources"):
        FL.run(cfg=CFG, sources=("sunspots",))
    with pytest.raises(ValueError, match="client"):
        FL.run(cfg=CFG, runner="dask")


def test_results_quick_smoke(tmp_path):
    from symtop_gen.analysis.report import main
    assert main(["--quick", "--members", "1", "--days", "0.1", "--out", str(tmp_path)]) == 0
    rep = (tmp_path / "report.md").read_text()
    for png in ("precession", "nulling", "nutation", "torque_ratio", "fluctuations", "spectra",
                "attitude_model", "cme"):
        assert (tmp_path / f"{png}.png").stat().st_size > 1000
        assert f"({png}.png)" in rep
    h = json.loads((tmp_path / "headline.json").read_text())
    assert set(h["sources"]) == {"radiation", "wind", "both"} and h["seed"] == 2026
    assert "seed 2026" in rep
    for s in h["sources"].values():        # the attitude-model headline, the raw figure beside it
        assert 0 <= s["residual_along_scan_mas"] < s["raw_along_scan_mas"]
    assert "## 6. What an attitude model cannot absorb" in rep and "## 7. A CME" in rep
