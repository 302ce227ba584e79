"""A shape's Taylor run under a fixed Sun off the reference Z axis (models.shape_taylor.PoleFrame):
the table kernels take p_hat along Z, so the run goes to p_hat's pole frame and maps back.
Against the exact motion; the same crossings as the run of the same motion with p_hat along Z;
a start whose nutation band reaches the reference Z axis is refused in words."""
import math

import numpy as np
import pytest

import symtop_gen as st
from symtop_gen.models import shape_presets as SP
from symtop_gen.models.pole_frame import state_to_pole

P = 4.514e-6
SPIN = 2 * math.pi / st.FAME_SPIN_PERIOD
SPINNER = SP.spinner_with_flared_shield()
BETA = math.radians(30.0)
P_OBLIQUE = np.array([0.6 * math.sin(BETA), 0.8 * math.sin(BETA), -math.cos(BETA)])
A = -5.0 / 13.0                       # a singular point of the spinner's shadow table


@pytest.mark.parametrize("partly_lit", ["continue", "stop"])
def test_a_shadowed_shape_runs_on_taylor_with_p_hat_off_z_and_meets_the_exact_motion(partly_lit):
    """The spinner at a shadowed Sun angle, inside one table piece, p_hat 30 deg off -Z: six
    hours against the exact motion (the pole frame is also the exact solution's)."""
    y0 = np.array([0.3, math.radians(60.0) + 0.2, 0.1, 0.0, 0.0, SPIN])
    te = np.linspace(0.0, 6 * 3600.0, 13)
    ex = st.exact_motion(SPINNER, y0, P_OBLIQUE, P)
    r = st.simulate(SPINNER, y0, te[-1], P_OBLIQUE, P, t_eval=te,
                    propagator=st.Taylor(partly_lit=partly_lit))
    assert r.status == 0 and r.method.startswith("taylor"), r.message
    e = np.max(np.abs(r.y - ex.state(te)), axis=1)
    # measured 2.2e-16 / 2.2e-16 / 2.8e-14 rad
    assert e[0] < 1e-12 and e[1] < 1e-12 and e[2] < 1e-10, e
    assert np.max(e[3:]) < 1e-15, e
    assert np.max(np.abs(r.y_final - ex.state(np.array([te[-1]]))[:, 0])) < 1e-10


def test_a_run_through_the_breakpoints_off_z_is_the_same_motion_as_along_z():
    """The spinner nutating across u = -5/13 (both sides shadow tables), once with p_hat = -Z
    and once in a frame turned so that p_hat is 30 deg off its -Z: the same motion, so the same
    crossings at the same times, and both states meet their exact motions."""
    z = np.array([0.0, 0.0, -1.0])
    y_z = np.array([0.0, math.acos(-A) + 5e-4, 0.0, 0.0, 0.0, SPIN])
    # the turned frame: R_B = R_A M^T with M = Rx(BETA), so p_B = M p_A
    c, s = math.cos(BETA), math.sin(BETA)
    M = np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])
    p_b = M @ z
    y_b = state_to_pole(y_z, M)
    te = np.linspace(0.0, 3 * 3600.0, 61)
    rz = st.simulate(SPINNER, y_z, te[-1], z, P, t_eval=te, propagator=st.Taylor())
    rb = st.simulate(SPINNER, y_b, te[-1], p_b, P, t_eval=te, propagator=st.Taylor())
    assert rz.status == rb.status == 0, (rz.message, rb.message)
    assert rb.method.startswith("taylor")
    assert len(rb.crossings) == len(rz.crossings) >= 20
    assert all(k == "breakpoint" for _, k in rb.crossings)
    tz = np.array([t for t, _ in rz.crossings])
    tb = np.array([t for t, _ in rb.crossings])
    # u' ~ 5e-6 /s at a crossing: 1e-6 s is 5e-12 in u
    assert np.max(np.abs(tb - tz)) < 1e-6
    ex = st.exact_motion(SPINNER, y_b, p_b, P)
    e = np.max(np.abs(rb.y - ex.state(te)), axis=1)
    assert e[0] < 1e-11 and e[1] < 1e-11 and e[2] < 1e-9, e


def test_a_band_that_reaches_the_reference_z_axis_is_refused_in_words():
    """Symmetry axis 1e-3 rad from the reference Z axis, nutating 2e-3 wide: the reference
    phi and psi have no branch to follow, and the refusal says so."""
    p_hat = np.array([math.sin(math.radians(120.0)), 0.0, math.cos(math.radians(120.0))])
    y0 = np.array([0.0, 1e-3, 0.0, 0.0, 0.0, SPIN])
    with pytest.raises(ValueError, match="pole frame"):
        st.simulate(SPINNER, y0, 3600.0, p_hat, P, propagator=st.Taylor())
