"""Instrument geometry (viewports, scan phase, transits, timing and attitude errors)."""
import math

import numpy as np
import pytest

import symtop_gen as st
from symtop_gen.analysis import instrument as INS

W = 2 * math.pi / st.FAME_SPIN_PERIOD
G = INS.FAME_BASIC_ANGLE


def R(phi, theta, psi):
    """Rz(psi) Rx(theta) Rz(phi), frame rotations (ref -> body), written out independently."""
    def rz(a):
        c, s = math.cos(a), math.sin(a)
        return np.array([[c, s, 0], [-s, c, 0], [0, 0, 1]])

    def rx(a):
        c, s = math.cos(a), math.sin(a)
        return np.array([[1, 0, 0], [0, c, s], [0, -s, c]])
    return rz(psi) @ rx(theta) @ rz(phi)


def free_spin(T, dt=10.0, phi0=0.4, theta0=0.7, psi0=0.2):
    """Torque-free spin about a fixed axis: theta, phi constant, psi = psi0 + W t."""
    t = np.arange(0.0, T + dt / 2, dt)
    y0 = np.array([phi0, theta0, psi0, 0.0, 0.0, W])
    r = st.simulate(st.FAME, y0, T, np.array([0.0, 0.0, -1.0]), 0.0, t_eval=t)
    return r.t, r.y


def test_viewport_directions_and_phase():
    y = np.array([[0.4], [0.7], [1.1], [0], [0], [W]])
    v = INS.viewport_directions(y)[0]
    Rt = R(0.4, 0.7, 1.1).T
    np.testing.assert_allclose(v[0], Rt @ [math.cos(G / 2), math.sin(G / 2), 0], atol=1e-15)
    np.testing.assert_allclose(v[1], Rt @ [math.cos(G / 2), -math.sin(G / 2), 0], atol=1e-15)
    assert math.isclose(float(v[0] @ v[1]), math.cos(G), rel_tol=1e-14)
    np.testing.assert_allclose(INS.spin_axes(y)[0], Rt @ [0, 0, 1], atol=1e-15)
    np.testing.assert_allclose(INS.scan_phases(y)[0], [1.1 + G / 2, 1.1 - G / 2])


def test_transit_of_star_on_scan_circle_at_known_phase():
    T = 3 * st.FAME_SPIN_PERIOD
    t, y = free_spin(T)
    psi_s = 2.0                                   # the star sits where viewport 1 is at psi_s
    star = R(0.4, 0.7, psi_s).T @ [math.cos(G / 2), math.sin(G / 2), 0]
    t1, t2 = INS.transit_times(t, y, star)
    first = (psi_s - 0.2) / W
    np.testing.assert_allclose(t1, first + st.FAME_SPIN_PERIOD * np.arange(3), atol=1e-6)
    np.testing.assert_allclose(t2, first + G / W + st.FAME_SPIN_PERIOD * np.arange(len(t2)),
                               atol=1e-6)
    assert len(t2) >= 2
    # a star 2 deg off the scan plane is not seen within a 0.5 deg half-width, but is within 3
    off = R(0.4, 0.7, psi_s).T @ [math.cos(G / 2) * math.cos(0.035),
                                   math.sin(G / 2) * math.cos(0.035), math.sin(0.035)]
    assert all(len(x) == 0 for x in INS.transit_times(t, y, off))
    assert len(INS.transit_times(t, y, off, half_width=math.radians(3))[0]) == 3


def test_timing_error_of_phase_offset_and_attitude_angle():
    T = 2 * st.FAME_SPIN_PERIOD
    t, y = free_spin(T)
    eps = 1e-4
    _, yp = free_spin(T, psi0=0.2 + eps)          # viewport ahead by eps: transits earlier
    ts, e = INS.timing_errors(t, y, yp, every=7)
    assert np.all(np.isfinite(e)) and len(ts) > 10
    np.testing.assert_allclose(e, -eps / W, atol=1e-7)
    _, yt = free_spin(T, theta0=0.7 + 3e-5)
    np.testing.assert_allclose(INS.attitude_angles(y, yt), 3e-5, rtol=1e-8)
    np.testing.assert_allclose(INS.attitude_angles(y, y), 0.0, atol=1e-15)


def test_ecliptic_round_trip():
    for lon, lat in ((0.3, -0.2), (2.5, 1.2), (-1.0, 0.0)):
        s = INS.star_direction(lon, lat)
        np.testing.assert_allclose(INS.ecliptic(s), [lon, lat], atol=1e-14)
    np.testing.assert_allclose(INS.ecliptic(np.array([0.0, 0.0, 1.0])), [0, 0])   # the Sun
    np.testing.assert_allclose(INS.ecliptic(np.array([1.0, 0.0, 0.0])), [math.pi / 2, 0])


def test_validation():
    t, y = free_spin(600.0)
    with pytest.raises(ValueError, match="basic_angle"):
        INS.viewport_directions(y, basic_angle=4.0)
    with pytest.raises(ValueError, match="star"):
        INS.transit_times(t, y, [1.0, 1.0, 0.0])
    with pytest.raises(ValueError, match="too sparse"):
        INS.transit_times(t[::20], y[:, ::20], [1.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="lat"):
        INS.star_direction(0.0, 2.0)
