"""Numerical check of the exact solution for ``make check``: the integrator returns to the
exact solution's turning point after n nutation periods."""
import math

import numpy as np

from symtop_gen.models.exact import exact_motion


def numeric_checks():
    """The compiled integrator over n nutation periods returns to theta0 with phi advanced by
    n Delta_phi (FAME, 35 deg Sun angle, 20 min spin, theta' = phi' = 0 at t = 0)."""
    import symtop_gen as st
    from symtop_gen.generated.constants import RADIATION_PRESSURE_1AU
    sc = st.FAME
    y0 = np.array([0.0, st.FAME_SUN_ANGLE, 0.0, 0.0, 0.0, 2 * math.pi / st.FAME_SPIN_PERIOD])
    p_hat = np.array([0.0, 0.0, -1.0])
    P = RADIATION_PRESSURE_1AU
    ex = exact_motion(sc, y0, p_hat, P)
    n = 50
    T = ex.nutation_period
    r = st.simulate(sc, y0, n * T, p_hat, P, rtol=1e-13, atol=1e-15)
    yf = r.y_final
    dth = abs(yf[1] - y0[1])
    dphi = abs(yf[0] - (y0[0] + n * ex.mean_precession_rate * T))
    ye = ex.state(n * T)[:, 0]
    dall = float(np.max(np.abs(ye[:3] - yf[:3])))
    return [
        (f"exact: compiled DOP853 (rtol 1e-13) after {n} nutation periods (T = {T:.6g} s): "
         "|theta - theta0| (rad)", dth, 1e-11, dth <= 1e-11),
        (f"exact: compiled DOP853 after {n} nutation periods: |phi - (phi0 + {n} Delta_phi)| "
         "(rad)", dphi, 1e-10, dphi <= 1e-10),
        ("exact: max |exact state(n T) - DOP853| over phi, theta, psi (rad)", dall, 1e-10,
         dall <= 1e-10),
    ]
