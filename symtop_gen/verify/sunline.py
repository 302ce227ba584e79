"""Numerical checks of the Sun-line frame for ``make check``: the frame rotation's effect on
the precession period, measured against its derived expectation (derive/sunline_frame.py)."""
import math

import numpy as np

from symtop_gen.generated import constants as C
from symtop_gen.generated import sunline as GL
from symtop_gen.models.spacecraft import check_state
from symtop_gen.models.sunline import orbit_state, orbit_vector


def momentum_azimuth(sc, t, y, orb=None):
    """Node (rad, unwrapped) of the angular momentum about +Z of the reference frame, for
    samples y (6, n) at times t: L = (sin th sin ph, -sin th cos ph, cos th) |L| as the spin
    axis (memo eq. 10, third row).  orb None: fixed-frame run (generated invariants), else a
    Sun-line run on that orbit vector (full body rate)."""
    from symtop_gen.generated import invariants as GI
    inv = np.empty(6)
    s = np.empty(5)
    az = np.empty(len(t))
    sun_angle = np.empty(len(t))
    for i in range(len(t)):
        yi = np.ascontiguousarray(y[:, i])
        if orb is None:
            GI.invariants(yi, sc.inertia, inv)
        else:
            GL.orbit_state(float(t[i]), orb, s)
            GL.invariants_sunline(yi, sc.inertia, s[2], inv)
        az[i] = math.atan2(inv[3], -inv[4])
        sun_angle[i] = math.atan2(math.hypot(inv[3], inv[4]), inv[5])
    return np.unwrap(az), sun_angle


def mean_period(t, az, turns):
    """(t at which az - az[0] first reaches 2 pi turns) / turns, linear interpolation."""
    d = (az - az[0]) * np.sign(az[-1] - az[0])
    goal = 2 * math.pi * turns
    k = int(np.argmax(d >= goal))
    if d[k] < goal or k == 0:
        raise ValueError(f"turns: the run does not complete {turns} turns")
    return float(t[k - 1] + (goal - d[k - 1]) * (t[k] - t[k - 1]) / (d[k] - d[k - 1])) / turns


def precession_period_shift(sc=None, y0=None, turns=3, days=31.0, dt=600.0, orbit="circular"):
    """The frame rotation's effect on the precession period.

    Runs the FAME case (y0 = (0, 35 deg, 0, 0, 0, 2 pi/1200 s) by default) in the fixed frame
    (st.simulate, Sun fixed) and in the Sun-line frame, measures the mean period of the
    angular momentum's node about the Sun line over `turns` turns, and compares with memo
    eq. 57 and with the expectation of derive.sunline_frame.precession_shift (at the initial
    Sun angle and node of L).  Returns a dict of periods (s) and relative rate shifts."""
    import symtop_gen as st
    sc = st.FAME if sc is None else sc
    w = 2 * math.pi / st.FAME_SPIN_PERIOD
    y0 = np.array([0.0, st.FAME_SUN_ANGLE, 0.0, 0.0, 0.0, w]) if y0 is None else check_state(y0)
    p = np.array([0.0, 0.0, -1.0])
    P = C.RADIATION_PRESSURE_1AU
    T = days * 86400.0
    te = np.arange(0.0, T, dt)
    rf = st.simulate(sc, y0, T, p, P, t_eval=te)
    orb = orbit_vector(orbit)
    rs = st.simulate(sc, y0, T, st.SunLine(p, P, orbit=orbit), t_eval=te)
    if rf.status != 0 or rs.status != 0:
        raise RuntimeError("precession_period_shift: a run stopped early: %s / %s"
                           % (rf.message, rs.message))
    azf, thf = momentum_azimuth(sc, rf.t, rf.y)
    azs, ths = momentum_azimuth(sc, rs.t, rs.y, orb)
    Tf, Ts = mean_period(rf.t, azf, turns), mean_period(rs.t, azs, turns)
    s0 = orbit_state(0.0, orbit)
    out = np.empty(5)
    GL.precession_rate_sunline(float(ths[0]), float(azs[0]), y0[5], s0[2], sc.geom, sc.inertia,
                               p, P * s0[4], out)
    om57, om1, om2 = out[0], out[3], out[4]
    GL.precession_rate_sunline(float(thf[0]), float(azf[0]), y0[5], 0.0, sc.geom, sc.inertia,
                               p, P, out)
    om57_fixed = out[0]
    T57 = 2 * math.pi / om57_fixed
    return {
        "period_fixed": Tf, "period_sunline": Ts, "period_eq57": T57,
        "period_expected_1st": 2 * math.pi / om1, "period_expected_2nd": 2 * math.pi / om2,
        "shift_vs_fixed": Tf / Ts - 1.0,                  # relative change of the mean rate
        "shift_vs_eq57": T57 / Ts - 1.0,
        "fixed_vs_eq57": T57 / Tf - 1.0,
        "expected_1st": om1 / om57 - 1.0, "expected_2nd": om2 / om57 - 1.0,
        "eps": s0[2] / om57, "sun_angle_range_sunline_deg": (math.degrees(ths.min()),
                                                             math.degrees(ths.max())),
    }


def numeric_checks():
    """NUMERIC_CHECKS entry (derive/registry.py): the measured shift of the FAME precession
    rate by the frame rotation vs the derived expectation, and the torque-free Sun-line run
    against the inertially fixed angular momentum."""
    import symtop_gen as st
    r = precession_period_shift()
    out = []
    d1 = abs(r["shift_vs_fixed"] - r["expected_1st"])
    d2 = abs(r["shift_vs_fixed"] - r["expected_2nd"])
    # eps = lambda'/Omega_p.  The first-order expectation leaves the second-order term (its
    # coefficient is -1.6 eps^2 for FAME); the second-order one the third-order remainder
    # (2.6 eps^3 for FAME, from the exact period of the reduced flow) plus the fast-top error
    # of eq 57 itself (the fixed-frame run's |rate / eq 57 - 1|).
    lim1 = 3 * r["eps"] ** 2
    lim2 = 10 * r["eps"] ** 3 + abs(r["fixed_vs_eq57"])
    out.append((f"Sun-line FAME: precession period {r['period_sunline'] / 86400:.5f} d vs fixed "
                f"frame {r['period_fixed'] / 86400:.5f} d (eq 57: {r['period_eq57'] / 86400:.5f} d):"
                f" rate shift {r['shift_vs_fixed']:.5e} vs 1st-order expectation "
                f"{r['expected_1st']:.5e}: |diff|", d1, lim1, d1 <= lim1))
    out.append((f"Sun-line FAME: rate shift {r['shift_vs_fixed']:.5e} vs 2nd-order expectation "
                f"{r['expected_2nd']:.5e}: |diff|", d2, lim2, d2 <= lim2))
    # torque-free: L fixed inertially, so L_sunline(t) = R_y(lambda(t)) L_sunline(0)
    sc = st.FAME
    y0 = np.array([0.0, st.FAME_SUN_ANGLE, 0.0, 1e-4, 2e-5, 2 * math.pi / st.FAME_SPIN_PERIOD])
    T = 5 * 86400.0
    rr = st.simulate(sc, y0, T, st.SunLine([0.0, 0.0, -1.0], 0.0, orbit="kepler",
                                           mean_anomaly0=0.3),
                     propagator=st.DOP853(rtol=1e-12, atol=1e-14))
    orb = orbit_vector("kepler", mean_anomaly0=0.3)
    s0, s1 = np.empty(5), np.empty(5)
    GL.orbit_state(0.0, orb, s0)
    GL.orbit_state(float(rr.t_final), orb, s1)
    i0, i1 = np.empty(6), np.empty(6)
    GL.invariants_sunline(y0, sc.inertia, s0[2], i0)
    GL.invariants_sunline(rr.y_final, sc.inertia, s1[2], i1)
    c, s = math.cos(s1[1]), math.sin(s1[1])
    Ry = np.array([[c, 0.0, -s], [0.0, 1.0, 0.0], [s, 0.0, c]])
    e = float(np.linalg.norm(Ry @ i0[3:] - i1[3:]) / np.linalg.norm(i0[3:]))
    out.append(("Sun-line torque-free 5 d (Kepler orbit): |R_y(lambda) L(0) - L(t)| / |L|", e,
                1e-10, e <= 1e-10))
    eT = abs(i1[1] - i0[1]) / i0[1]
    out.append(("Sun-line torque-free 5 d (Kepler orbit): relative kinetic-energy drift", eT,
                1e-10, eT <= 1e-10))
    return out
