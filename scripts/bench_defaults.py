"""The defaults' accuracy (docs/background/integrators.md, "The default propagator"): FAME over
a span (default 365.25 days) in the Sun-line frame (circular and Kepler orbits) with the former
default DOP853(rtol=1e-10, atol=1e-12), the new default Taylor() and Taylor(tol=1e-14), final
state against Taylor(tol=1e-18); and on the fixed Sun the default DOP853 against st.Exact.

    python scripts/bench_defaults.py [DAYS]

Axis: the angle between the spin axes (rad); spin phase: |d psi| (rad).  One timed run after
a warm-up run of one day (compilation out of the times)."""
import math
import sys
import time

import numpy as np

import symtop_gen as st
from symtop_gen.generated.constants import RADIATION_PRESSURE_1AU as P

DAY = 86400.0
W = 2 * math.pi / st.FAME_SPIN_PERIOD
Y0 = np.array([0.0, st.FAME_SUN_ANGLE, 0.0, 0.0, 0.0, W])
Z = [0.0, 0.0, -1.0]


def axis(y):
    f, t = y[0], y[1]
    return np.array([math.sin(t) * math.sin(f), -math.sin(t) * math.cos(f), math.cos(t)])


def run(model, T, **kw):
    st.simulate(st.FAME, Y0, DAY, *model, **kw)
    t = time.perf_counter()
    r = st.simulate(st.FAME, Y0, T, *model, **kw)
    return r, time.perf_counter() - t


def row(name, r, dt, ref):
    ang = float(np.linalg.norm(np.cross(axis(r.y_final), axis(ref.y_final))))
    print(f"{name:40s} {dt:7.3f} s  steps {r.n_steps:7d}  axis {ang:.1e} rad  "
          f"spin phase {abs(r.y_final[2] - ref.y_final[2]):.1e} rad  [{r.choice}]")


def main(days=365.25):
    T = days * DAY
    for orbit, kw in (("circular", {}), ("kepler", dict(eccentricity=0.0167, mean_anomaly0=0.9))):
        env = (st.SunLine(Z, P, orbit=orbit, **kw),)
        ref, _ = run(env, T, propagator=st.Taylor(tol=1e-18))
        for name, k in ((f"Sun line {orbit}: DOP853(1e-10, 1e-12)", dict(propagator=st.DOP853())),
                        (f"Sun line {orbit}: default", {}),
                        (f"Sun line {orbit}: Taylor(tol=1e-14)",
                         dict(propagator=st.Taylor(tol=1e-14)))):
            row(name, *run(env, T, **k), ref)
    ref, _ = run((Z, P), T, propagator=st.Exact())
    r, dt = run((Z, P), T)
    row("fixed Sun: default (vs st.Exact)", r, dt, ref)
    print(r.message)


if __name__ == "__main__":
    main(*(float(a) for a in sys.argv[1:2]))
