"""st.exact_motion for any axisymmetric shape (models.exact.ShapeExactMotion: V(u) = -P int k du
by quadrature, the chi representation of the partly lit shield): FAME built from bands against
st.FAME's elliptic closed form, and a non-FAME preset against DOP853."""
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
DAY = 86400.0
BANDS = from_spacecraft(st.FAME)


@pytest.mark.parametrize("y0", [[0.0, st.FAME_SUN_ANGLE, 0.0, 0.0, 0.0, SPIN],
                                [0.3, math.radians(60.0), 0.1, 2e-6, -1e-5, SPIN]])
def test_fame_from_bands_exact_is_fames_closed_form(y0):
    a = st.exact_motion(st.FAME, y0, Z, P)
    b = st.exact_motion(BANDS, y0, Z, P)
    assert a.regime == "fully lit" and b.regime == "partly lit"
    # measured 1e-16 and 1.4e-15
    assert b.nutation_period == pytest.approx(a.nutation_period, rel=1e-13)
    assert b.mean_precession_rate == pytest.approx(a.mean_precession_rate, rel=1e-12)
    t = np.linspace(0.0, 30 * DAY, 301)
    # measured 3.6e-12 rad (psi) over 30 days
    assert np.max(np.abs(a.state(t) - b.state(t))) < 1e-10
    np.testing.assert_allclose(b.state(np.array([0.0]))[:, 0], y0, rtol=0, atol=1e-14)


def test_a_sunshield_disk_exact_against_dop853():
    sc = SP.gaia_like_sunshield()
    w = 2 * math.pi / SP.GAIA_SPIN_PERIOD
    th = SP.GAIA_SUN_ANGLE
    wp = design.shape_precession_rate(sc, th, w, Z, RADIATION_PRESSURE_1AU)
    y0 = [0.0, th, 0.0, 1.05 * wp, 0.0, w]          # near the steady precession: stays in range
    ex = st.exact_motion(sc, y0, Z, RADIATION_PRESSURE_1AU)
    te = np.linspace(0.0, 10 * DAY, 121)
    r = st.simulate(sc, y0, 10 * DAY, Z, RADIATION_PRESSURE_1AU, t_eval=te,
                    propagator=st.DOP853(1e-13, 1e-15))
    assert r.status == 0
    # measured 2.9e-11 rad (psi), 1.5e-11 (phi) over 10 days
    assert np.max(np.abs(ex.state(te) - r.y)) < 5e-10
    E = [ex.invariants(y)[1] for y in ex.state(te).T]
    assert np.ptp(E) <= 1e-13 * abs(E[0])
    # the Exact propagator runs the shape's System
    rx = st.simulate(sc, y0, 10 * DAY, Z, RADIATION_PRESSURE_1AU, t_eval=te,
                     propagator=st.Exact())
    assert rx.method.startswith("exact") and np.array_equal(rx.y, ex.state(te))
    assert rx.drift["energy"] < 1e-12


@pytest.mark.parametrize("y0", [[0.0, st.FAME.alpha - 0.002, 0.0, 0.0, 2e-5, SPIN],
                                [0.4, math.radians(79.9), 0.2, 0.0, -1e-3, SPIN]])
def test_a_nutation_across_a_breakpoint_is_fames_crossing_solution(y0):
    # FAME from bands nutating across the lit / partly lit breakpoint u = -cos(alpha): the
    # shape's piecewise Chebyshev pieces between breakpoints against st.FAME's own crossing
    # representation (the generated cone and top forms, pieces in chi and s)
    a = st.exact_motion(st.FAME, y0, Z, P)
    b = st.exact_motion(BANDS, y0, Z, P)
    assert a.regime == "crossing" and b.regime == "across breakpoints"
    assert b.nutation_period == pytest.approx(a.nutation_period, rel=1e-13)
    assert b.mean_precession_rate == pytest.approx(a.mean_precession_rate, rel=1e-11)
    t = np.linspace(0.0, 30 * DAY, 1201)
    sa, sb = a.state(t), b.state(t)
    # measured 1.0e-11 rad (psi) and 2e-16 rad/s over 30 days
    assert np.max(np.abs(sa[:3] - sb[:3])) < 1e-10
    assert np.max(np.abs(sa[3:] - sb[3:])) < 1e-13
    np.testing.assert_allclose(b.state(np.array([0.0]))[:, 0], y0, rtol=0, atol=1e-14)
    E = [b.invariants(y)[1] for y in sb[:, ::40].T]
    assert np.ptp(E) <= 1e-12 * abs(E[0])


def test_what_the_shape_exact_motion_does_not_cover_is_refused_by_name():
    """With shadows=False the Gaia-like shield's closed forms end at 48 deg: a nutation that
    leaves them, or a start past them, is refused by name.  With the shadow table (the
    default) the same nutation is solved, its turning point past 48 deg."""
    from symtop_gen.models.shape import AxisymmetricSpacecraft
    shaded = SP.gaia_like_sunshield()
    sc = AxisymmetricSpacecraft(shaded.shape, shaded.I_xy, shaded.I_z, shadows=False)
    w = 2 * math.pi / SP.GAIA_SPIN_PERIOD
    y0 = [0.0, SP.GAIA_SUN_ANGLE, 0.0, 0.0, 0.0, w]
    with pytest.raises(ValueError, match="leaves the shape's range"):
        st.exact_motion(sc, y0, Z, RADIATION_PRESSURE_1AU)
    with pytest.raises(ValueError, match="outside the shape's range"):
        st.exact_motion(sc, [0.0, math.radians(60.0), 0.0, 0.0, 0.0, w], Z, RADIATION_PRESSURE_1AU)
    ex = st.exact_motion(shaded, y0, Z, RADIATION_PRESSURE_1AU)
    assert max(ex.turning_points) > math.acos(-sc.closed_form_range[1])
