"""Record the results of every model x propagator x formulation that runs today, so that a
change of the machinery behind st.simulate can be shown to leave them unchanged.

    python scripts/system_baseline.py tests/data/system_baseline.npz

tests/test_system_matrix.py runs the same cases (CASES below) and compares: bit for bit where
the arithmetic is unchanged, else within the run's tolerance.  The file records the commit and
the CPU it was written on.
"""
import math
import platform
import subprocess
import sys
from pathlib import Path

import numpy as np

import symtop_gen as st
from symtop_gen.environment.pressure import RadiationField, SolarWindField

P = 4.514e-6
SPIN = 2 * math.pi / st.FAME_SPIN_PERIOD
TH = st.FAME_SUN_ANGLE
DAY = 86400.0
Y0 = [0.0, TH, 0.0, 0.0, 0.0, SPIN]
Y0_EXACT = [0.3, TH, 0.1, 2 * math.pi / (10 * DAY), 1e-5, SPIN]
Z = [0.0, 0.0, -1.0]
TILT = [math.sin(0.2), 0.0, -math.cos(0.2)]
GEN = None


def general():
    return st.GeneralSpacecraft.from_spacecraft(st.FAME, I_x=100.0, I_y=118.0)


def fields():
    rad = RadiationField().realize(0.0, 3 * DAY, 600.0, seed=11)
    wind = SolarWindField().realize(0.0, 3 * DAY, 600.0, seed=12)
    return st.PressureFields([rad, wind])


def partly_lit_y0():
    # Sun angle just below alpha with a tilt rate that carries the axis across the boundary
    a = st.FAME.alpha
    return [0.0, a - 0.002, 0.0, 0.0, 2e-5, SPIN]


def cases():
    """name -> (args, kwargs) of st.simulate."""
    te = np.linspace(0.0, 5 * DAY, 201)
    te2 = np.linspace(0.0, 2 * DAY, 97)
    pole = [0.0, 0.15, 0.0, 0.0, -2e-5, SPIN]
    c = {
        "fixed_z": ((st.FAME, Y0, 5 * DAY, Z, P), dict(t_eval=te)),
        "fixed_tilt": ((st.FAME, Y0, 5 * DAY, TILT, P), dict(t_eval=te)),
        "fixed_noeval": ((st.FAME, Y0, 2 * DAY, Z, P), {}),
        "fixed_P0": ((st.FAME, Y0, 2 * DAY, Z, 0.0), dict(t_eval=te2)),
        "fixed_stop": ((st.FAME, partly_lit_y0(), 2 * DAY, Z, P), dict(t_eval=te2, partly_lit="stop")),
        "fixed_partly": ((st.FAME, partly_lit_y0(), 2 * DAY, Z, P), dict(t_eval=te2)),
        "fixed_partly_noeval": ((st.FAME, partly_lit_y0(), 1 * DAY, Z, P), {}),
        "fixed_scipy": ((st.FAME, Y0, 0.2 * DAY, Z, P), dict(t_eval=te2 / 10, method="scipy")),
        "scaled": ((st.FAME, Y0, 5 * DAY, Z, P), dict(t_eval=te, propagator=st.DOP853(
            1e-13, 1e-15, state="scaled", partly_lit="stop"))),
        "scaled_tilt": ((st.FAME, Y0, 5 * DAY, TILT, P), dict(propagator=st.DOP853(
            1e-13, 1e-15, state="scaled", partly_lit="stop"))),
        "taylor_z": ((st.FAME, Y0, 5 * DAY, Z, P), dict(t_eval=te, propagator=st.Taylor(1e-15))),
        # the fully lit form in the reference frame, as recorded ("continue" now runs a p_hat
        # off Z in its pole frame: another path, tested in tests/test_taylor_partly_lit.py)
        "taylor_tilt": ((st.FAME, Y0, 5 * DAY, TILT, P),
                        dict(t_eval=te, propagator=st.Taylor(1e-15, partly_lit="stop"))),
        "exact": ((st.FAME, Y0_EXACT, 5 * DAY, Z, P), dict(t_eval=te, propagator=st.Exact())),
        "sym_quat": ((st.FAME, Y0, 2 * DAY, TILT, P), dict(t_eval=te2, formulation="quaternion")),
        "sym_auto_pole": ((st.FAME, pole, 2 * DAY, Z, 0.0), dict(t_eval=te2, formulation="auto")),
        "gen_euler": ((general(), Y0, 2 * DAY, TILT, P), dict(t_eval=te2)),
        "gen_quat": ((general(), Y0, 2 * DAY, TILT, P), dict(t_eval=te2, formulation="quaternion")),
        "gen_auto": ((general(), pole, 2 * DAY, Z, 0.0), dict(t_eval=te2, formulation="auto")),
        # the Sun-line runs were DOP853 runs (the default there is now Taylor)
        "sunline_circ": ((st.FAME, Y0, 5 * DAY, st.SunLine(Z, P)),
                         dict(t_eval=te, propagator=st.DOP853())),
        "sunline_kep": ((st.FAME, Y0, 5 * DAY, st.SunLine(Z, P, orbit="kepler",
                                                         mean_anomaly0=1.0)),
                        dict(t_eval=te, propagator=st.DOP853())),
        "sunline_noeval": ((st.FAME, Y0, 2 * DAY, st.SunLine(Z, P)),
                           dict(propagator=st.DOP853())),
        "fields": ((st.FAME, Y0, 2.5 * DAY, fields()), dict(t_eval=te2)),
        "fields_noeval": ((st.FAME, Y0, 1 * DAY, fields()), {}),
    }
    y0s = np.tile(Y0, (4, 1))
    y0s[:, 1] += np.linspace(0, 0.01, 4)
    c["ens_fixed"] = ((st.FAME, y0s, 2 * DAY, Z, P * np.linspace(0.9, 1.1, 4)), dict(t_eval=te2))
    y0p = np.tile(partly_lit_y0(), (3, 1))
    y0p[0, 1] = TH
    c["ens_partly"] = ((st.FAME, y0p, 1 * DAY, Z, P), dict(t_eval=te2 / 2))
    c["ens_sunline"] = ((st.FAME, y0s[:2], 1 * DAY, st.SunLine(Z, P)),
                        dict(t_eval=te2 / 2, propagator=st.DOP853()))
    return c


FIELDS = ("t", "y", "t_final", "y_final", "status", "n_steps", "n_rhs", "y_quat")


def record(res):
    out = {}
    for f in FIELDS:
        v = getattr(res, f)
        if v is not None:
            out[f] = np.asarray(v, dtype=np.float64)
    sr = res.stop_reason
    out["stop_reason"] = np.array(repr(sr))
    out["crossings"] = np.array(repr(res.crossings))
    out["segments"] = np.array(repr(res.segments))
    out["method"] = np.array(str(res.method))
    for k, v in res.drift.items():
        out["drift." + k] = np.asarray(v, dtype=np.float64)
    return out


def run(name):
    args, kw = cases()[name]
    return st.simulate(*args, **kw)


def main(path):
    data = {}
    for name in cases():
        r = record(run(name))
        for k, v in r.items():
            data[f"{name}/{k}"] = v
        print(name, r.get("status"), r["stop_reason"], r.get("n_steps"))
    try:
        rev = subprocess.run(["git", "rev-parse", "HEAD"], capture_output=True, text=True,
                             cwd=Path(__file__).parent).stdout.strip()
    except OSError:
        rev = "?"
    data["_meta/commit"] = np.array(rev)
    data["_meta/cpu"] = np.array(cpu_model())
    import numba
    data["_meta/numba"] = np.array(numba.__version__)
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(path, **data)


def cpu_model():
    """The CPU as numba compiles for it: the model name and LLVM's host CPU (a virtual
    machine's model name can be as coarse as "AMD EPYC", which spans generations that LLVM
    compiles to different instructions)."""
    import llvmlite.binding as ll
    name = platform.processor()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                name = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return f"{name} / {ll.get_host_cpu_name()}"


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "tests/data/system_baseline.npz")
