"""The Taylor method for a shape on a piece where k(u) = a0 + a1 u (models.shape_taylor: the
memo's generated Taylor kernels with k1 = a1, k0 = a0): FAME from bands against st.FAME's own
Taylor run, a sunshield disk against its exact motion (quadrature of V(u), an independent
route), the stop at a breakpoint against DOP853's crossing, a partly lit piece with p_hat off
Z (in its pole frame), and the refusal of a table piece off the Sun-line Z axis (along Z,
tests/test_shape_table_taylor.py runs the other pieces)."""
import math

import numpy as np
import pytest

import symtop_gen as st
from symtop_gen import design
from symtop_gen.generated.constants import RADIATION_PRESSURE_1AU
from symtop_gen.models import shape_presets as SP
from symtop_gen.models.shape import from_spacecraft

P = 4.514e-6
SPIN = 2 * math.pi / st.FAME_SPIN_PERIOD
Z = np.array([0.0, 0.0, -1.0])
TILT = np.array([math.sin(0.3), 0.0, -math.cos(0.3)])
DAY = 86400.0
BANDS = from_spacecraft(st.FAME)


@pytest.mark.parametrize("p_hat", [Z, TILT])
def test_fame_from_bands_in_taylor_is_fames_taylor_run(p_hat):
    y0 = [0.1, st.FAME_SUN_ANGLE, 0.2, 1e-6, 2e-6, SPIN]
    te = np.linspace(0.0, 30 * DAY, 31)
    # partly_lit="stop": st.FAME's one fully lit form in the reference frame, the kernel the
    # shape's piece runs (with "continue" and p_hat off Z, st.FAME runs in p_hat's pole frame)
    a = st.simulate(st.FAME, y0, 30 * DAY, p_hat, P, t_eval=te,
                    propagator=st.Taylor(tol=1e-15, partly_lit="stop"))
    b = st.simulate(BANDS, y0, 30 * DAY, p_hat, P, t_eval=te,
                    propagator=st.Taylor(tol=1e-15, partly_lit="stop"))
    assert a.status == b.status == 0 and b.method.startswith("taylor")
    # the same kernel with the bands' (a1, a0) for st.FAME's (k1, k0): measured 1.8e-12 rad
    assert np.max(np.abs(a.y - b.y)) < 1e-10
    assert b.drift["energy"] < 1e-12


def test_a_sunshield_disk_in_taylor_against_its_exact_motion():
    sc = SP.gaia_like_sunshield()
    w = 2 * math.pi / SP.GAIA_SPIN_PERIOD
    th = SP.GAIA_SUN_ANGLE
    wp = design.shape_precession_rate(sc, th, w, Z, RADIATION_PRESSURE_1AU)
    y0 = [0.0, th, 0.0, 1.05 * wp, 0.0, w]
    te = np.linspace(0.0, 10 * DAY, 41)
    ex = st.exact_motion(sc, y0, Z, RADIATION_PRESSURE_1AU)
    r = st.simulate(sc, y0, 10 * DAY, Z, RADIATION_PRESSURE_1AU, t_eval=te,
                    propagator=st.Taylor(tol=1e-16))
    assert r.status == 0
    assert np.max(np.abs(r.y[:3] - ex.state(te)[:3])) < 1e-9
    assert np.max(np.abs(r.y[3:] - ex.state(te)[3:])) < 1e-13


def test_taylor_with_partly_lit_stop_stops_at_a_breakpoint_where_dop853_crosses_it():
    # nutating across the shield's lit / partly lit breakpoint u = -cos(alpha)
    y0 = [0.0, st.FAME.alpha - 0.002, 0.0, 0.0, 2e-5, SPIN]
    r = st.simulate(BANDS, y0, 3600.0, Z, P, propagator=st.Taylor(partly_lit="stop"))
    d = st.simulate(BANDS, y0, 3600.0, Z, P, propagator=st.DOP853(1e-13, 1e-15))
    assert r.status == 1 and r.stop_reason == "breakpoint_above"
    assert d.crossings[0][1] == "breakpoint"
    # measured 5.8e-11 s
    assert abs(r.t_final - d.crossings[0][0]) < 1e-8
    # there u = -cos(theta) is -cos(alpha)
    assert abs(math.cos(r.y_final[1]) - math.cos(st.FAME.alpha)) < 1e-12


def test_a_partly_lit_piece_with_p_hat_off_z_runs_in_the_pole_frame():
    """FAME from bands at 85 deg (the shield partly lit: a closed form fitted as a table, whose
    kernels take p_hat along Z), p_hat tilted: the run goes to p_hat's pole frame
    (shape_taylor.PoleFrame) and meets st.FAME's exact partly lit motion."""
    y0 = [0.0, math.radians(85.0), 0.0, 0.0, 0.0, SPIN]      # the shield partly lit
    te = np.linspace(0.0, 3600.0, 13)
    r = st.simulate(BANDS, y0, te[-1], TILT, P, t_eval=te, propagator=st.Taylor())
    assert r.status == 0 and r.method.startswith("taylor"), r.message
    ex = st.exact_motion(st.FAME, y0, TILT, P)
    e = np.max(np.abs(r.y - ex.state(te)), axis=1)
    assert e[0] < 1e-11 and e[1] < 1e-11 and e[2] < 1e-10, e


def test_taylor_refuses_a_shadowed_piece_off_the_sun_line_z_axis_naming_the_table():
    sc = SP.spinner_with_flared_shield()
    y0 = [0.0, math.radians(60.0), 0.0, 0.0, 0.0, SPIN]      # k(u) from the shadow table
    # the Sun-line frame turns about its own axis: no pole frame holds p_hat there, and the
    # table kernels take p_hat along its Z axis (under a fixed Sun the run goes to p_hat's
    # pole frame: tests/test_shape_taylor_pole_frame.py)
    with pytest.raises(ValueError, match="the shadow table") as e:
        st.simulate(sc, y0, 3600.0, st.SunLine(TILT, P), propagator=st.Taylor())
    # Exact() is offered only where the model has an exact solution (the fixed Sun)
    assert "Exact()" not in str(e.value)


@pytest.mark.parametrize("orbit", ["circular", "kepler"])
def test_fame_from_bands_in_the_sun_line_frame_is_fames_taylor_run(orbit):
    y0 = [0.1, st.FAME_SUN_ANGLE, 0.2, 1e-6, 2e-6, SPIN]
    te = np.linspace(0.0, 30 * DAY, 31)
    env = st.SunLine(Z, P, orbit=orbit)
    a = st.simulate(st.FAME, y0, 30 * DAY, env, t_eval=te, propagator=st.Taylor(tol=1e-15))
    b = st.simulate(BANDS, y0, 30 * DAY, env, t_eval=te, propagator=st.Taylor(tol=1e-15))
    c = st.simulate(BANDS, y0, 30 * DAY, env, t_eval=te, propagator=st.DOP853(1e-13, 1e-15))
    assert a.status == b.status == c.status == 0
    # the same kernel with the bands' (a1, a0); the mean rates differ (st.FAME's second-order
    # Sun-line rate, the shape's initial rates), which changes only the round-off: measured
    # 1.8e-12 (circular) and 1.1e-13 rad (Kepler); against DOP853 7e-10 rad
    assert np.max(np.abs(a.y - b.y)) < 1e-10
    assert np.max(np.abs(c.y - b.y)) < 5e-9
    assert b.drift["axial_rate"] < 1e-13
