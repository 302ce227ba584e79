"""The continuous reference-frame Euler angles of a pole-frame motion (symtop_gen.models.pole_frame)
and the exact solution with p_hat off the Z axis, over many precession periods.

The reference here is independent of the module: the reference-frame angles are taken by atan2
from R_pole M (matrices built in this file), on a path sampled densely enough that np.unwrap
follows them; the module must give the same branch from the sparse samples alone.
"""
import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as hs

import symtop_gen as st
from symtop_gen.generated.constants import RADIATION_PRESSURE_1AU as P1
from symtop_gen.models import pole_frame as PF


def _rz(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])


def _rx(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, s], [0.0, -s, c]])


def _pole_rotation(p):
    """Some M with M p = e_z (rows: an orthonormal frame whose third vector is p)."""
    a = np.array([1.0, 0.0, 0.0]) if abs(p[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    ex = np.cross(a, p)
    ex /= np.linalg.norm(ex)
    return np.array([ex, np.cross(p, ex), p])


def _reference_atan2(M, ph, th, ps):
    R = _rz(ps) @ _rx(th) @ _rz(ph) @ M
    return math.atan2(R[2, 0], -R[2, 1]), math.atan2(R[0, 2], R[1, 2])


def _unit(v):
    v = np.asarray(v, dtype=float)
    return v / np.linalg.norm(v)


@given(p=hs.tuples(*[hs.floats(-1, 1)] * 3).filter(lambda v: 0.2 < np.linalg.norm(v)),
       th_c=hs.floats(0.05, math.pi - 0.05), width=hs.floats(0.0, 0.2),
       rate=hs.floats(-3.0, 3.0), wobble=hs.floats(0.0, 1.0), spin=hs.floats(-40.0, 40.0),
       start=hs.floats(-10.0, 10.0))
def test_branch_follows_the_unwrapped_angles(p, th_c, width, rate, wobble, spin, start):
    """Along a path that winds the node several times round p_hat while theta nutates inside its
    band, reference_branch on every 50th sample equals the densely unwrapped atan2 values."""
    M = _pole_rotation(_unit(p))
    lo, hi = max(1e-3, th_c - width), min(math.pi - 1e-3, th_c + width)
    beta = math.acos(max(-1.0, min(1.0, M[2, 2])))
    clear = min(abs(b - t) for b in (beta, math.pi - beta) for t in (lo, hi))
    inside = any(lo <= b <= hi for b in (beta, math.pi - beta))
    s = np.linspace(0.0, 1.0, 20001)
    ph = start + 2 * math.pi * rate * s + wobble * np.sin(7 * s)
    th = 0.5 * (lo + hi) + 0.5 * (hi - lo) * np.sin(23 * s)
    ps = spin * 2 * math.pi * s
    if inside or clear < 2e-2:
        if inside:
            with pytest.raises(ValueError, match="nutation band"):
                PF.branch_table(M, (lo, hi), (ph[0], th[0], ps[0]), (0.0, 0.0))
        return
    raw = np.array([_reference_atan2(M, a, b, c) for a, b, c in zip(ph, th, ps)])
    assert np.max(np.abs((np.diff(raw, axis=0) + math.pi) % (2 * math.pi) - math.pi)) < 1.0, \
        "the dense path is not dense enough for np.unwrap"
    truth = np.unwrap(raw, axis=0) + 2 * math.pi * np.array([3.0, -5.0])   # any start branch
    br = PF.branch_table(M, (lo, hi), (ph[0], th[0], ps[0]), truth[0])
    for j in range(0, s.size, 50):
        f, g = PF.reference_branch(M.ravel(), br, ph[j], th[j], ps[j], raw[j, 0], raw[j, 1])
        assert abs(f - truth[j, 0]) < 1e-9 and abs(g - truth[j, 1]) < 1e-9, (j, f, g, truth[j])


def _axis_state(p_hat, sun_angle, azimuth, spin_phase=0.4, dtheta=0.0):
    """Euler state with the symmetry axis at sun_angle from -p_hat (azimuth about p_hat), at the
    FAME spin rate."""
    M = _pole_rotation(p_hat)
    a = M.T @ np.array([math.sin(sun_angle) * math.cos(azimuth),
                        math.sin(sun_angle) * math.sin(azimuth), -math.cos(sun_angle)])
    return np.array([math.atan2(a[0], -a[1]), math.acos(a[2]), spin_phase, 0.0, dtheta,
                     2 * math.pi / st.FAME_SPIN_PERIOD])


# (p_hat, Sun angle deg): the axis's cone about p_hat round the Z axis or not, in each regime
OFF_Z = {
    "fully lit, cone clear of Z": (_unit([0.94, 0.0, -0.34]), 40.0),
    "fully lit, cone round Z": (_unit([0.2, -0.3, -0.93]), 50.0),
    "fully lit, p_hat near +Z": (_unit([0.1, 0.05, 0.99]), 35.0),
    "partly lit, cone clear of Z": (_unit([0.5, 0.8, 0.1]), 85.0),
    "crossing, cone round Z": (_unit([-0.3, 0.1, -0.95]), 80.0),
}


@pytest.mark.parametrize("name", list(OFF_Z))
def test_exact_motion_off_z_over_precession_periods(name):
    """With p_hat off Z the exact solution's phi and psi stay on the branch a reference-frame
    integrator follows, over three precession periods sampled only nine times (before, phi and
    psi drifted by 2 pi per precession period where the cone does not go round Z)."""
    p_hat, xi = OFF_Z[name]
    y0 = _axis_state(p_hat, math.radians(xi), 1.0,
                     dtheta=1e-6 if name.startswith("crossing") else 0.0)
    ex = st.exact_motion(st.FAME, y0, p_hat, P1)
    assert ex.regime == name.split(",")[0], ex.regime
    T = 3 * 2 * math.pi / abs(ex.mean_precession_rate)
    te = np.linspace(0.0, T, 9)
    r = st.simulate(st.FAME, y0, T, p_hat, P1, t_eval=te,
                    propagator=st.DOP853(rtol=1e-12, atol=1e-14))
    assert r.status == 0, r.message
    d = np.abs(ex.state(te) - r.y).max(axis=1)
    assert d[0] < 1e-6 and d[2] < 1e-5 and d[1] < 1e-7, d


def test_exact_motion_refuses_a_band_through_z():
    """A nutation band that holds the reference Z axis's direction: the motion's figures stand
    (they do not depend on the frame), its reference-frame state is refused by name."""
    p_hat = _unit([0.6, 0.0, -0.8])                 # Z is 36.87 deg from -p_hat
    y0 = _axis_state(p_hat, math.acos(0.8), 2.0, dtheta=1e-3)
    ex = st.exact_motion(st.FAME, y0, p_hat, P1)
    M, _ = PF.rotation_to_pole(p_hat)                # the same motion with p_hat = +Z
    same = st.exact_motion(st.FAME, PF.state_to_pole(y0, M), [0.0, 0.0, 1.0], P1)
    assert abs(ex.nutation_period / same.nutation_period - 1) < 1e-12
    assert abs(ex.mean_precession_rate / same.mean_precession_rate - 1) < 1e-10
    with pytest.raises(ValueError, match=r"y0 / p_hat: the symmetry axis's nutation band"):
        ex.state([0.0, 86400.0])
    with pytest.raises(ValueError, match=r"y0 / p_hat: the symmetry axis's nutation band"):
        st.simulate(st.FAME, y0, 86400.0, p_hat, P1, propagator=st.Exact())
