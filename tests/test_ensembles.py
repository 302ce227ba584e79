"""st.simulate_many: bit-identical to member-by-member st.simulate; events and drift per member;
validation.  Correctness only, no timings."""
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import symtop_gen as st


def _same(a, b):
    """b may be a default run: its message adds the accuracy it holds at the end."""
    assert a.status == b.status and a.stop_reason == b.stop_reason
    assert b.message.split("; default DOP853")[0] == a.message
    assert a.n_steps == b.n_steps and a.n_rhs == b.n_rhs
    assert a.t_final == b.t_final
    np.testing.assert_array_equal(a.y_final, b.y_final)
    np.testing.assert_array_equal(a.t, b.t)
    np.testing.assert_array_equal(a.y, b.y)
    assert a.drift == b.drift


def test_bit_identical_to_simulate(fame):
    sc, y0, p, P, w = fame
    rng = np.random.default_rng(1)
    N = 8
    y0s = np.tile(y0, (N, 1))
    y0s[:, 1] += rng.uniform(-0.02, 0.02, N)
    y0s[:, 3] = rng.normal(scale=1e-6, size=N)
    y0s[:, 4] = rng.normal(scale=1e-6, size=N)
    Ps = P * rng.uniform(0.5, 1.5, N)
    Ps[3] = 0.0                                   # one torque-free member
    scs = [sc.replace(albedo_cone=float(a)) for a in rng.uniform(0.1, 0.5, N)]
    T = 2 * 86400.0
    te = np.linspace(0.0, T, 25)
    ens = st.simulate_many(scs, y0s, T, p, Ps, te)
    assert len(ens) == N and ens.y.shape == (N, 6, 25) and np.all(ens.status == 0)
    for i in range(N):
        _same(ens.member(i), st.simulate(scs[i], y0s[i], T, p, Ps[i], t_eval=te))
    # energy: T + V(u) under torque, kinetic torque-free; both conserved (derive/exact.py)
    assert np.all(ens.drift["energy"] <= 1e-9) and np.all(ens.drift["L_p"] <= 1e-9)
    assert np.all(ens.drift["axial_rate"] <= 1e-10)


def test_single_spacecraft_no_grid(fame):
    sc, y0, p, P, w = fame
    y0s = np.stack([y0, y0 + [0, 0.01, 0, 0, 0, 0]])
    ens = st.simulate_many(sc, y0s, 3600.0, p, P)
    assert "angular_momentum" not in ens.drift and np.all(ens.drift["energy"] <= 1e-9)
    for i in range(2):
        _same(ens.member(i), st.simulate(sc, y0s[i], 3600.0, p, P))


def test_events_per_member(fame):
    """Member 1 has a cone angle just above its Sun angle and nods: it stops partly lit;
    member 0 runs to the end."""
    sc, y0, p, P, w = fame
    sc2 = sc.replace(alpha=y0[1] + 1e-4, h=3.0)
    y1 = y0.copy()
    y1[4] = 1e-5
    te = np.linspace(0.0, 3600.0, 13)
    ens = st.simulate_many([sc, sc2], np.stack([y0, y1]), 3600.0, p, P, te)
    assert ens.status.tolist() == [0, 1]
    assert ens.stop_reason == [None, "shield_partly_lit"]
    assert ens.t_final[1] < 3600.0 and ens.n_filled[1] < 13
    assert np.all(np.isnan(ens.y[1, :, ens.n_filled[1]:]))
    _same(ens.member(1), st.simulate(sc2, y1, 3600.0, p, P, t_eval=te, partly_lit="stop"))


def test_per_member_p_hat(fame):
    sc, y0, p, P, w = fame
    c, s = math.cos(0.01), math.sin(0.01)
    phs = np.array([p, [0.0, s, -c]])
    ens = st.simulate_many(sc, np.stack([y0, y0]), 3600.0, phs, P)
    # member 0 (p_hat along Z) runs rhs_symtop_z, member 1 rhs_symtop: both as st.simulate
    for i in range(2):
        _same(ens.member(i), st.simulate(sc, y0, 3600.0, phs[i], P))


@pytest.mark.parametrize("kw,match", [
    (dict(y0s=np.zeros((2, 5))), "y0s must have shape"),
    (dict(y0s=np.array([[0, 0.6, 0, 0, 0, 0.005], [0, 0.0, 0, 0, 0, 0.005]])), r"y0s\[1\]"),
    (dict(sc=[st.FAME]), "list of N = 2"),
    (dict(sc="x"), "sc must be"),
    (dict(t_end=-1.0), "t_end must be > 0"),
    (dict(P=[1e-6, -1.0]), r"P\[1\]"),
    (dict(P=np.ones(3)), "P must be a scalar or"),
    (dict(p_hat=[0, 0, -2.0]), "p_hat must be a unit vector"),
    (dict(p_hat=np.zeros((3, 3))), "p_hat must have shape"),
    (dict(t_eval=[0.0, 10.0, 5.0]), "t_eval must be"),
    (dict(p_hat=[0.0, -1.0, 0.0]), "member 0"),
])
def test_validation(fame, kw, match):
    sc, y0, p, P, w = fame
    args = dict(sc=sc, y0s=np.stack([y0, y0]), t_end=100.0, p_hat=p, P=P, t_eval=None)
    args.update(kw)
    with pytest.raises(ValueError, match=match):
        st.simulate_many(**args)


def test_bench_quick_runs(tmp_path):
    """scripts/bench.py --quick on tiny spans writes its table (correctness of the script only)."""
    root = Path(__file__).resolve().parent.parent
    out = tmp_path / "bench.md"
    r = subprocess.run([sys.executable, str(root / "scripts" / "bench.py"), "--quick",
                        "--out", str(out)], cwd=root, capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-3000:]
    text = out.read_text()
    assert "compiled" in text and "lambdify" in text and "ns" in text
